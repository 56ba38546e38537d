// The sample avatar, loaded once per benchmark program.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "plugins/assimp/assimp_importer.h"
#include "runtime/core/data_path.h"
#include "runtime/model/avatar_description.h"

namespace avatara::bench {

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
