// The sample avatar, loaded once per benchmark program.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "plugins/assimp/assimp_importer.h"
#include "runtime/core/data_path.h"
#include "runtime/model/avatar_description.h"

namespace avatara::bench {

// A folder in the system's temporary folder for one benchmark program, removed with this object.
// Held by a function-local static, it goes at exit after what the static holds beside it.
struct ScratchFolder {
  std::filesystem::path path;
  explicit ScratchFolder(const std::string& name)
      : path(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ScratchFolder(ScratchFolder&& other) noexcept : path(std::move(other.path)) { other.path.clear(); }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

inline std::string sampleAvatarPath() { return std::string(AVATARA_SOURCE_DIR) + "/samples/avatars/makehuman/avatar.xml"; }

inline Result<model::Avatar> loadSample() {
  const plugins::AssimpImporter importer;
  return model::loadAvatar(sampleAvatarPath(), importer, DataSearchPath::fromEnvironment());
}

inline const model::Avatar& sampleAvatar() {
  static const model::Avatar avatar = [] {
    auto loaded = loadSample();
    if (!loaded) {
      std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
      std::exit(1);
    }
    return std::move(loaded).value();
  }();
  return avatar;
}

}  // namespace avatara::bench
