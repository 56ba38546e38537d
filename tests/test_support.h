// What the suites share: where the sample avatar is, and loading it with the real importer.
#pragma once

#include <string>

#include "plugins/assimp/assimp_importer.h"
#include "runtime/core/data_path.h"
#include "runtime/model/avatar_description.h"

namespace avatara::test {

inline std::string sourcePath(const std::string& relative) { return std::string(AVATARA_SOURCE_DIR) + "/" + relative; }
inline std::string sampleAvatarPath() { return sourcePath("samples/avatars/makehuman/avatar.xml"); }

inline Result<model::Avatar> loadAvatarFile(const std::string& file) {
  const plugins::AssimpImporter importer;
  return model::loadAvatar(file, importer, DataSearchPath::fromEnvironment());
}

}  // namespace avatara::test
