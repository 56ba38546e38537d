// A sphincter for orbicularis oris (pucker, lip press), beyond the paper. An ellipse with
// semi-axes lx, ly around a centre, in the face's x–y plane. Inside it
//   f = 1 − sqrt(ly²·x² + lx²·y²) / (lx·ly)      (x, y relative to the centre)
// is 1 at the centre and 0 on the rim. At contraction c a point moves toward the centre by the
// fraction c·K·f of its offset, and forward (+z) by c·push·f. Depth is limited by the region
// the sphincter is restricted to (the lips), not by the ellipse.
#pragma once

#include <span>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "runtime/face/linear_muscle.h"

namespace avatara::face {

struct SphincterMuscle {
  std::string name;
  glm::vec3 center{0.0f};
  glm::vec2 semiAxes{0.03f, 0.015f};  // lx, ly
  float elasticity = 0.4f;            // K: fraction of the offset to the centre closed at c = 1
  float push = 0.004f;                // forward displacement at the centre at c = 1, mesh units

  float falloff(const glm::vec3& p) const;  // f, 0 outside the ellipse
  glm::vec3 displacement(const glm::vec3& p, float contraction) const;
  bool operator==(const SphincterMuscle&) const = default;
};

inline BoundField bind(const SphincterMuscle& muscle, std::span<const glm::vec3> rest, std::span<const float> weight = {}) {
  return bindMuscle(muscle, rest, weight);
}

}  // namespace avatara::face
