// Physique-style skin weights (DESIGN.md): each link of the skeleton — a joint's bone, from the
// joint toward its children — carries a capsule envelope with an inner and an outer radius.
// Full weight inside the inner, falling smoothly to zero at the outer; where envelopes overlap
// (around a joint) the weights blend; at most four links per vertex, normalised. Radii come
// from the mesh: the typical distance of the skin the link is nearest to.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/body/skeleton.h"
#include "runtime/body/skin_weights.h"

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
};

// One envelope per joint that moves skin (end sites and joints with no bone are skipped).
std::vector<Envelope> fitEnvelopes(const Skeleton& skeleton, std::span<const glm::vec3> positions,
                                   const EnvelopeOptions& options = {});

SkinWeights envelopeWeights(const std::vector<Envelope>& envelopes, std::span<const glm::vec3> positions,
                            const EnvelopeOptions& options = {});

}  // namespace avatara::body
