// The volume a patch of surface encloses as seen from a point: the sum of the signed
// tetrahedra from the point to each triangle. For the skin round a joint, seen from the
// joint's centre, rigid motion of the limbs about the joint keeps it exactly, while a limb
// that collapses into the joint (a deltoid vanishing into the chest, issue 18) loses it — the
// measure `--metrics` reports for the shoulders.
#pragma once

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "runtime/geometry/mesh.h"

namespace avatara::geometry {

// Σ over `patch` (indices into `triangles`) of (a−apex)·((b−apex)×(c−apex))/6: positive for
// triangles wound counter-clockwise seen from outside, facing away from the apex.
double coneVolume(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                  std::span<const std::uint32_t> patch, const glm::vec3& apex);

}  // namespace avatara::geometry
