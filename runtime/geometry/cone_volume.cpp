#include "runtime/geometry/cone_volume.h"

#include <glm/geometric.hpp>

namespace avatara::geometry {

double coneVolume(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                  std::span<const std::uint32_t> patch, const glm::vec3& apex) {
  double volume = 0.0;
  for (std::uint32_t t : patch) {
    const Triangle& tri = triangles[t];
    const glm::vec3 a = positions[tri[0]] - apex, b = positions[tri[1]] - apex, c = positions[tri[2]] - apex;
    volume += double(glm::dot(a, glm::cross(b, c)));
  }
  return volume / 6.0;
}

}  // namespace avatara::geometry
