// Reads an avatar description (docs/avatar-description.md): the XML file naming an avatar's
// parts, their meshes, regions, landmarks and materials. Meshes are read through a
// MeshImporter; relative file names are resolved through a DataSearchPath.
#pragma once

#include <filesystem>

#include "runtime/core/data_path.h"
#include "runtime/core/result.h"
#include "runtime/model/avatar.h"

namespace avatara::io {
class MeshImporter;
}

namespace avatara::model {

inline constexpr int kAvatarDescriptionVersion = 1;

Result<Avatar> loadAvatar(const std::filesystem::path& description, const io::MeshImporter& importer,
                          const DataSearchPath& searchPath);

}  // namespace avatara::model
