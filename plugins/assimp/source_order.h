// Importers deliver a mesh's vertices in the order faces first use them; the file lists them in
// its own order, which is the order other tools (and vertex ids in other people's data) use.
// For the formats where that order is plain to read — Wavefront OBJ, Collada .dae and .zae —
// this reads the file's position list and puts the welded vertices back in it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/geometry/mesh.h"

namespace avatara::plugins {

// The positions of `object` (a node name) in file order, or empty when the format is not one
// of those above or the object is not found.
std::vector<glm::vec3> readSourcePositions(const std::filesystem::path& file, const std::string& object);

// Renumbers the mesh's vertices by their place in `source` (matched by position, to within
// float parsing differences); vertices not found keep their relative order after the others.
// Returns how many vertices were matched.
std::size_t reorderToSource(geometry::Mesh& mesh, const std::vector<glm::vec3>& source);

}  // namespace avatara::plugins
