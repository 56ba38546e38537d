// Axis-aligned bounding box, in the mesh's own units.
#pragma once

#include <limits>
#include <span>

#include <glm/vec3.hpp>
#include <glm/common.hpp>

namespace avatara::geometry {

struct Aabb {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};

  bool empty() const { return min.x > max.x; }
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return empty() ? glm::vec3(0.0f) : max - min; }
  // Corner k of 8: bits 0, 1, 2 of k pick the maximum on x, y, z.
  glm::vec3 corner(int k) const { return {k & 1 ? max.x : min.x, k & 2 ? max.y : min.y, k & 4 ? max.z : min.z}; }

  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void extend(const Aabb& other) {
    if (other.empty()) return;
    extend(other.min);
    extend(other.max);
  }
  static Aabb of(std::span<const glm::vec3> points) {
    Aabb box;
    for (const auto& p : points) box.extend(p);
    return box;
  }
};

}  // namespace avatara::geometry
