#include "runtime/face/rotator.h"

#include <cmath>

namespace avatara::face {

const char* rotatorTag(RotatorKind kind) {
  switch (kind) {
    case RotatorKind::Jaw: return "jaw";
    case RotatorKind::Eyelid: return "eyelid";
    case RotatorKind::Lip: return "lip";
    case RotatorKind::Tongue: return "tongue";
  }
  return "jaw";
}

std::optional<RotatorKind> rotatorKind(std::string_view tag) {
  for (RotatorKind kind : {RotatorKind::Jaw, RotatorKind::Eyelid, RotatorKind::Lip, RotatorKind::Tongue})
    if (tag == rotatorTag(kind)) return kind;
  return std::nullopt;
}

glm::vec3 rotateAboutX(const glm::vec3& p, const glm::vec3& pivot, float angle) {
  // Eqs. 3–5 as printed: a right-handed turn about +x, which takes +z toward −y, so points in
  // front of the pivot go down and points below it go back.
  const float c = std::cos(angle), s = std::sin(angle);
  const float y = p.y - pivot.y, z = p.z - pivot.z;
  return {p.x, pivot.y + y * c - z * s, pivot.z + y * s + z * c};
}

void BoundRotation::apply(std::span<glm::vec3> positions, std::span<glm::vec3> normals, float angle) const {
  if (angle == 0.0f) return;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    glm::vec3& p = positions[vertices[i]];
    p = rotateAboutX(p, pivot, angle * weights[i]);
  }
  if (!rigid || normals.size() != positions.size()) return;
  for (glm::vec3& n : normals) n = rotateAboutX(n, glm::vec3(0.0f), angle);
}

}  // namespace avatara::face
