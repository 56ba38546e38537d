// Jaw, eyelid and lip rotators (paper eqs. 3–5): vertices of a weighted region turn about the x
// axis through a pivot,
//   y' = y·cosθ − z·sinθ,   z' = y·sinθ + z·cosθ      (relative to the pivot)
// each by its region weight times θ, so the chin drops smoothly into the cheeks and an upper
// lid slides over the eyeball about the eye's centre. θ > 0 turns the front of the face
// downward: the jaw opens, an upper lid closes. A lip rotator turns one lip about a pivot below
// or above it (θ < 0 on a pivot below the lower lip tucks it up and back under the upper teeth,
// as for f and v), which no linear muscle of Waters' model can do. A tongue rotator turns the
// tongue about its root (θ < 0 raises its tip to the ridge behind the upper teeth: l, d, t, n).
#pragma once

#include <cstdint>
#include <span>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace avatara::face {

enum class RotatorKind { Jaw, Eyelid, Lip, Tongue };

// The element a rotator of a kind is written as in a muscle layout (jaw, eyelid, lip, tongue),
// and back.
const char* rotatorTag(RotatorKind kind);
std::optional<RotatorKind> rotatorKind(std::string_view tag);

struct Rotator {
  std::string name;
  RotatorKind kind = RotatorKind::Jaw;
  glm::vec3 pivot{0.0f};
  float minAngle = 0.0f;  // radians
  float maxAngle = 0.4f;

  float clamp(float angle) const { return angle < minAngle ? minAngle : (angle > maxAngle ? maxAngle : angle); }
  bool operator==(const Rotator&) const = default;
};

// A rotator bound to one mesh: the region's vertices with their weights.
struct BoundRotation {
  std::uint32_t mesh = 0;  // index of the mesh within the rig
  glm::vec3 pivot{0.0f};
  std::vector<std::uint32_t> vertices;
  std::vector<float> weights;
  bool rigid = false;  // the whole mesh at weight 1 (teeth, tongue): it turns without deforming

  // Turns the bound vertices of `positions` (which start at rest) by weight·θ; a rigid turn
  // turns `normals` with them, so they need not be recomputed.
  void apply(std::span<glm::vec3> positions, std::span<glm::vec3> normals, float angle) const;
};

// The rotation of one point by θ about the x axis through a pivot (eqs. 3–5).
glm::vec3 rotateAboutX(const glm::vec3& p, const glm::vec3& pivot, float angle);

}  // namespace avatara::face
