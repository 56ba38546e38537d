// Waters' linear muscle (1987): a vector muscle fixed to bone at its attachment V1 and inserted
// into soft tissue at V2. Contraction c pulls skin inside a cone around V1→V2 toward V1:
//   A = cos(μ/Ω · π/2)                        angular falloff, μ = ∠(V1V2, V1P) ≤ Ω
//   R = cos((1 − D/Rs) · π/2)      for D < Rs  rising from V1 to the strongest ring at Rs
//   R = cos((D − Rs)/(Rf − Rs) · π/2)  for Rs ≤ D ≤ Rf, fading to 0 at Rf
//   P' = P + c · K · A · R · (V1 − P)/D
// The static part K·A·R·(V1 − P)/D is computed once per vertex when the muscle is bound to a
// mesh; a frame is then c times a sparse list of vectors.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace avatara::face {

struct LinearMuscle {
  std::string name;
  glm::vec3 attachment{0.0f};  // V1, on bone
  glm::vec3 insertion{0.0f};   // V2, in the skin
  float zoneAngle = 0.5f;      // Ω, half-angle of the cone, radians, in (0, π)
  float innerRadius = 0.02f;   // Rs, from V1
  float outerRadius = 0.04f;   // Rf, from V1, > Rs
  float elasticity = 0.01f;    // K: displacement at full contraction, mesh units

  // The factor A·R for a point, 0 outside the zone of influence.
  float influence(const glm::vec3& p) const;
  // The displacement of p at contraction c (before region weighting).
  glm::vec3 displacement(const glm::vec3& p, float contraction) const;
  bool operator==(const LinearMuscle&) const = default;
};

// A muscle, rotator or sphincter bound to a mesh: the vertices it can move, and for each the
// displacement (or weight) at full strength.
struct BoundField {
  std::vector<std::uint32_t> vertices;
  std::vector<glm::vec3> full;  // displacement at contraction 1

  // positions[v] += c · full[v] for every bound vertex.
  void apply(std::span<glm::vec3> positions, float contraction) const;
};

// Binds any muscle with a `displacement(p, c)` to rest positions; `weight`, if not empty, scales
// each vertex (a region restricting the muscle, e.g. to the upper lip), one per position.
template <typename Muscle>
BoundField bindMuscle(const Muscle& muscle, std::span<const glm::vec3> rest, std::span<const float> weight) {
  BoundField field;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const float w = weight.empty() ? 1.0f : weight[i];
    if (w <= 0.0f) continue;
    const glm::vec3 d = muscle.displacement(rest[i], 1.0f) * w;
    if (d == glm::vec3(0.0f)) continue;
    field.vertices.push_back(static_cast<std::uint32_t>(i));
    field.full.push_back(d);
  }
  return field;
}

inline BoundField bind(const LinearMuscle& muscle, std::span<const glm::vec3> rest, std::span<const float> weight = {}) {
  return bindMuscle(muscle, rest, weight);
}

}  // namespace avatara::face
