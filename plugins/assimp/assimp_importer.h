// io::MeshImporter through assimp. Each scene node with meshes becomes one object, named after
// the node, in world space. Assimp hands out vertices per face corner; they are welded back to
// the file's positions, polygons are triangulated and normals recomputed from the welded mesh.
#pragma once

#include "runtime/io/mesh_importer.h"

namespace avatara::plugins {

class AssimpImporter final : public io::MeshImporter {
 public:
  Result<io::ImportedScene> read(const std::filesystem::path& file) const override;
};

}  // namespace avatara::plugins
