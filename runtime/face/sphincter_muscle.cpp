#include "runtime/face/sphincter_muscle.h"

#include <cmath>

namespace avatara::face {

float SphincterMuscle::falloff(const glm::vec3& p) const {
  const float x = p.x - center.x;
  const float y = p.y - center.y;
  const float lx = semiAxes.x, ly = semiAxes.y;
  const float f = 1.0f - std::sqrt(ly * ly * x * x + lx * lx * y * y) / (lx * ly);
  return f > 0.0f ? f : 0.0f;
}

glm::vec3 SphincterMuscle::displacement(const glm::vec3& p, float contraction) const {
  const float f = falloff(p);
  if (f == 0.0f) return glm::vec3(0.0f);
  const glm::vec3 towardCentre(center.x - p.x, center.y - p.y, 0.0f);
  return contraction * f * (elasticity * towardCentre + glm::vec3(0.0f, 0.0f, push));
}

}  // namespace avatara::face
