// Physique-style skin weights (DESIGN.md): each link of the skeleton — a joint's bone, from the
// joint toward its children — carries a capsule envelope with an inner and an outer radius.
// Full weight inside the inner, falling smoothly to zero at the outer; where envelopes overlap
// (around a joint) the weights blend; at most four links per vertex, normalised. Radii come
// from the mesh: the typical distance of the skin the link is nearest to, by area, so that a
// densely modelled face does not widen the neck's envelope until it takes the mouth. A vertex
// is shared only among its link's ancestors and descendants, so that one finger never takes
// weight from the next (they lie closer together than they are thick).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/body/skeleton.h"
#include "runtime/body/skin_weights.h"
#include "runtime/geometry/mesh.h"

namespace avatara::body {

struct Envelope {
  std::uint16_t joint = 0;
  glm::vec3 start{0.0f}, end{0.0f};  // the link's segment, in the rest pose
  float inner = 0.0f, outer = 0.0f;

  float distance(const glm::vec3& p) const;
  float weight(const glm::vec3& p) const;
};

struct EnvelopeOptions {
  float innerScale = 0.85f;   // inner radius: this share of the link's typical skin distance
  float outerScale = 1.6f;    // outer radius: this share of it
  float competition = 0.35f;  // links farther than the nearest by more than this share of its
                              // distance do not compete (the other leg, the other arm)
  int skeletalReach = 3;      // links more joints than this away from the nearest (along the
                              // skeleton) do not compete; three lets the armpit blend from the
                              // chest through the clavicle into the arm
};

// One envelope per joint that moves skin (end sites and joints with no bone are skipped). With
// no triangles every vertex counts alike in the radii.
std::vector<Envelope> fitEnvelopes(const Skeleton& skeleton, std::span<const glm::vec3> positions,
                                   std::span<const geometry::Triangle> triangles = {}, const EnvelopeOptions& options = {});

// With triangles, which branch of the skeleton a vertex belongs to is read over the surface.
SkinWeights envelopeWeights(const Skeleton& skeleton, const std::vector<Envelope>& envelopes,
                            std::span<const glm::vec3> positions, std::span<const geometry::Triangle> triangles = {},
                            const EnvelopeOptions& options = {});

}  // namespace avatara::body
