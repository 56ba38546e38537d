// Importers such as assimp hand out one vertex per face corner (or per UV/normal seam). Welding
// maps those corners back to the file's shared positions: corners with bit-identical positions
// are one vertex. Exact equality, not a tolerance: distinct vertices that merely lie close (the
// two lips of a closed mouth) must stay distinct.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace avatara::geometry {

struct Welding {
  std::vector<glm::vec3> positions;       // unique, in order of first appearance
  std::vector<std::uint32_t> vertexOf;    // for each input corner, its index in positions
};

Welding weldByPosition(std::span<const glm::vec3> corners);

}  // namespace avatara::geometry
