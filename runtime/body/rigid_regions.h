// Skin that must move with one joint exactly: the lids and sockets around the eyeballs, which
// ride rigidly on the head. Envelope weights give that skin a share of the neck (the head's
// capsule and the neck's overlap across the face), so a nod carries the lids a few millimetres
// off the eyeballs and the eyes seem to bulge out of their sockets (issue 18). Inside a sphere
// the weights are replaced by the one joint; across a shell outside it they blend back into
// the computed ones, so no seam shows.
#pragma once

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "runtime/body/skin_weights.h"

namespace avatara::body {

struct RigidRegion {
  glm::vec3 centre{0.0f};
  float inner = 0.0f;  // all on `joint` within this distance
  float outer = 0.0f;  // the computed weights again from this distance on
  std::uint16_t joint = 0;
};

SkinWeights lockRegions(const SkinWeights& weights, std::span<const glm::vec3> positions, std::span<const RigidRegion> regions);

}  // namespace avatara::body
