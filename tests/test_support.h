// What the suites share: where the sample avatar is, and loading it with the real importer.
#pragma once

#include <string>

#include <QtGlobal>

#include "plugins/assimp/assimp_importer.h"
#include "runtime/core/data_path.h"
#include "runtime/model/avatar_description.h"

namespace avatara::test {

inline std::string sourcePath(const std::string& relative) { return std::string(AVATARA_SOURCE_DIR) + "/" + relative; }
inline std::string sampleAvatarPath() { return sourcePath("samples/avatars/makehuman/avatar.xml"); }

// A file of Debian's test data (assimp-testmodels), found through the data search path.
inline std::filesystem::path dataFile(const std::string& name) {
  auto path = DataSearchPath::fromEnvironment().resolve(name, "/");
  if (!path) qFatal("%s", path.error().message.c_str());
  return *path;
}

inline Result<model::Avatar> loadAvatarFile(const std::string& file) {
  const plugins::AssimpImporter importer;
  return model::loadAvatar(file, importer, DataSearchPath::fromEnvironment());
}

}  // namespace avatara::test
