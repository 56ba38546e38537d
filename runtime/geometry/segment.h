// The point of a segment nearest a point, and the distance to it: the test of a capsule, an
// envelope or a bone's skin (a degenerate segment is its first end).
#pragma once

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace avatara::geometry {

inline glm::vec3 nearestOnSegment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float length2 = glm::dot(ab, ab);
  const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
  return a + t * ab;
}

inline float distanceToSegment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  return glm::distance(p, nearestOnSegment(p, a, b));
}

}  // namespace avatara::geometry
