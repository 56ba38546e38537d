#include "runtime/face/linear_muscle.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace avatara::face {

namespace {
constexpr float kHalfPi = 1.57079632679f;
}

float LinearMuscle::influence(const glm::vec3& p) const {
  const glm::vec3 toPoint = p - attachment;
  const float d = glm::length(toPoint);
  if (d <= 0.0f || d > outerRadius) return 0.0f;
  const glm::vec3 axis = insertion - attachment;
  const float axisLength = glm::length(axis);
  if (axisLength <= 0.0f) return 0.0f;
  const float cosMu = glm::dot(toPoint, axis) / (d * axisLength);
  const float mu = std::acos(std::clamp(cosMu, -1.0f, 1.0f));
  if (mu >= zoneAngle) return 0.0f;
  const float angular = std::cos(mu / zoneAngle * kHalfPi);
  const float radial = d < innerRadius ? std::cos((1.0f - d / innerRadius) * kHalfPi)
                                       : std::cos((d - innerRadius) / (outerRadius - innerRadius) * kHalfPi);
  return angular * std::max(radial, 0.0f);
}

glm::vec3 LinearMuscle::displacement(const glm::vec3& p, float contraction) const {
  const float factor = influence(p);
  if (factor == 0.0f) return glm::vec3(0.0f);
  const glm::vec3 toAttachment = attachment - p;
  return contraction * elasticity * factor * toAttachment / glm::length(toAttachment);
}

void BoundField::apply(std::span<glm::vec3> positions, float contraction) const {
  if (contraction == 0.0f) return;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) positions[vertices[i]] += contraction * full[i];
}

}  // namespace avatara::face
