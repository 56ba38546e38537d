// The runtime's door for mesh files. The runtime declares it; a plugin (assimp) implements it,
// so the runtime itself links no importer library.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/geometry/mesh.h"
#include "runtime/model/material.h"

namespace avatara::io {

struct ImportedMesh {
  geometry::Mesh mesh;     // welded to the file's positions, triangulated, normals computed
  std::string material;    // name of the file's material, or empty
};

struct ImportedScene {
  std::filesystem::path file;
  std::vector<ImportedMesh> meshes;       // in the file's order; mesh.name is the object's name
  std::vector<model::Material> materials;
};

class MeshImporter {
 public:
  virtual ~MeshImporter() = default;
  // Reads every mesh of the file, in the file's units, with node transforms applied.
  virtual Result<ImportedScene> read(const std::filesystem::path& file) const = 0;
};

}  // namespace avatara::io
