#include "runtime/body/carried_triangle.h"

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "runtime/body/skin_weights.h"

namespace avatara::body {

std::optional<CarriedTriangle> carryTriangle(const SkinWeights& weights, std::span<const glm::vec3> rest,
                                             const geometry::Triangle& corners) {
  const glm::vec3 normal = glm::cross(rest[corners[1]] - rest[corners[0]], rest[corners[2]] - rest[corners[0]]);
  if (glm::length(normal) < 2e-7f) return std::nullopt;  // twice the area: under 0.1 mm²
  std::vector<Influence> sum;
  for (std::uint32_t corner : corners)
    for (const Influence& in : weights.of(corner)) {
      auto it = std::find_if(sum.begin(), sum.end(), [&](const Influence& s) { return s.joint == in.joint; });
      if (it == sum.end()) sum.push_back(in);
      else it->weight += in.weight;
    }
  std::sort(sum.begin(), sum.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
  CarriedTriangle t;
  t.corners = corners;
  t.restNormal = glm::normalize(normal);
  float total = 0.0f, kept = 0.0f;
  for (const Influence& in : sum) total += in.weight;
  for (std::size_t k = 0; k < sum.size() && k < 4; ++k) t.joints[k] = sum[k].joint, t.weights[k] = sum[k].weight, kept += sum[k].weight;
  for (float& w : t.weights) w /= kept > 0.0f ? kept : 1.0f;
  t.strongest = sum.empty() || total <= 0.0f ? 1.0f : sum.front().weight / total;
  return t;
}

glm::vec3 expectedNormal(const CarriedTriangle& t, std::span<const glm::mat4> skinning) {
  glm::vec3 expected(0.0f);
  for (std::size_t k = 0; k < 4; ++k)
    if (t.weights[k] > 0.0f) expected += t.weights[k] * (glm::mat3(skinning[t.joints[k]]) * t.restNormal);
  return expected;
}

bool insideOut(const CarriedTriangle& t, std::span<const glm::mat4> skinning, std::span<const glm::vec3> positions) {
  const glm::vec3 expected = expectedNormal(t, skinning);
  const glm::vec3& a = positions[t.corners[0]];
  return glm::dot(glm::cross(positions[t.corners[1]] - a, positions[t.corners[2]] - a), expected) < 0.0f;
}

}  // namespace avatara::body
