// Skin weights: up to four joints per vertex with weights summing to one (paper eq. 7), kept
// partitioned by influence count so that skinning runs a loop specialised for 1, 2, 3 or 4
// influences without a branch per vertex, as ozz-animation does.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

namespace avatara::body {

inline constexpr int kMaxInfluences = 4;

struct Influence {
  std::uint16_t joint = 0;
  float weight = 0.0f;
};

// One vertex's influences as authored (any order, any count up to kMaxInfluences).
using VertexInfluences = std::array<Influence, kMaxInfluences>;

struct SkinWeights {
  // For influence count k (1..4), batches[k-1] lists its vertices with k joints and k weights
  // each, interleaved per vertex.
  struct Batch {
    std::vector<std::uint32_t> vertices;
    std::vector<std::uint16_t> joints;  // vertices.size() × k
    std::vector<float> weights;         // vertices.size() × k
  };
  std::array<Batch, kMaxInfluences> batches;
  std::size_t vertexCount = 0;
  std::uint16_t maxJoint = 0;  // the largest joint index used, for validation

  // Builds the batches: drops zero weights, keeps the strongest four, normalises to sum 1.
  // A vertex with no weight at all is bound to `fallbackJoint`.
  static SkinWeights fromInfluences(const std::vector<VertexInfluences>& influences, std::uint16_t fallbackJoint = 0);
  // The normalised influences of one vertex (for tests and tools; not a hot path).
  std::vector<Influence> of(std::uint32_t vertex) const;

  // The vertices `pick` chooses (given a vertex's joints and weights) and the others, as two
  // sets of weights over the same vertices: skinning each, with its own method, into the same
  // output writes every vertex once.
  using Pick = std::function<bool(std::span<const std::uint16_t> joints, std::span<const float> weights)>;
  std::pair<SkinWeights, SkinWeights> split(const Pick& pick) const;
};

}  // namespace avatara::body
