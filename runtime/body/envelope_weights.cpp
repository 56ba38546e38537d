#include "runtime/body/envelope_weights.h"

#include "runtime/core/angles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace avatara::body {

namespace {

std::vector<glm::vec3> worldPositions(const Skeleton& skeleton) {
  std::vector<glm::vec3> world(skeleton.size());
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const int parent = skeleton.joints[i].parent;
    world[i] = (parent < 0 ? glm::vec3(0.0f) : world[std::size_t(parent)]) + skeleton.joints[i].offset;
  }
  return world;
}

}  // namespace

float Envelope::distance(const glm::vec3& p) const {
  const glm::vec3 axis = end - start;
  const float length2 = glm::dot(axis, axis);
  const float t = length2 > 0.0f ? std::clamp(glm::dot(p - start, axis) / length2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (start + t * axis));
}

float Envelope::weight(const glm::vec3& p) const {
  const float d = distance(p);
  if (d <= inner) return 1.0f;
  if (d >= outer) return 0.0f;
  return 0.5f + 0.5f * std::cos(kPiF * (d - inner) / (outer - inner));
}

std::vector<Envelope> fitEnvelopes(const Skeleton& skeleton, std::span<const glm::vec3> positions,
                                   const EnvelopeOptions& options) {
  const std::vector<glm::vec3> world = worldPositions(skeleton);
  std::vector<Envelope> envelopes;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    if (skeleton.joints[j].endSite) continue;
    glm::vec3 tip(0.0f);
    int children = 0;
    for (std::size_t c = 0; c < skeleton.size(); ++c)
      if (skeleton.joints[c].parent == int(j)) {
        tip += world[c];
        ++children;
      }
    if (children == 0) continue;
    Envelope e;
    e.joint = std::uint16_t(j);
    e.start = world[j];
    e.end = tip / float(children);
    envelopes.push_back(e);
  }
  // Radii from the skin each link is nearest to: the median distance.
  std::vector<std::vector<float>> nearest(envelopes.size());
  for (const glm::vec3& p : positions) {
    std::size_t best = 0;
    float bestDistance = std::numeric_limits<float>::max();
    for (std::size_t e = 0; e < envelopes.size(); ++e) {
      const float d = envelopes[e].distance(p);
      if (d < bestDistance) {
        bestDistance = d;
        best = e;
      }
    }
    if (!envelopes.empty()) nearest[best].push_back(bestDistance);
  }
  for (std::size_t e = 0; e < envelopes.size(); ++e) {
    auto& d = nearest[e];
    float typical = glm::length(envelopes[e].end - envelopes[e].start) * 0.25f;
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
      typical = std::max(d[d.size() / 2], 1e-4f);
    }
    envelopes[e].inner = options.innerScale * typical;
    envelopes[e].outer = options.outerScale * typical;
  }
  return envelopes;
}

SkinWeights envelopeWeights(const std::vector<Envelope>& envelopes, std::span<const glm::vec3> positions,
                            const EnvelopeOptions& options) {
  std::vector<VertexInfluences> influences(positions.size());
  std::vector<float> distances(envelopes.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    float nearestDistance = std::numeric_limits<float>::max();
    std::size_t nearest = 0;
    for (std::size_t e = 0; e < envelopes.size(); ++e) {
      distances[e] = envelopes[e].distance(positions[v]);
      if (distances[e] < nearestDistance) {
        nearestDistance = distances[e];
        nearest = e;
      }
    }
    // Candidates: envelopes that hold the vertex and are about as near as the nearest link.
    std::vector<Influence> found;
    const float reach = nearestDistance * (1.0f + options.competition) + 1e-4f;
    for (std::size_t e = 0; e < envelopes.size(); ++e) {
      if (distances[e] > reach) continue;
      const float w = envelopes[e].weight(positions[v]);
      if (w > 0.0f) found.push_back({envelopes[e].joint, w});
    }
    if (found.empty() && !envelopes.empty()) found.push_back({envelopes[nearest].joint, 1.0f});
    std::sort(found.begin(), found.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    for (std::size_t k = 0; k < found.size() && k < std::size_t(kMaxInfluences); ++k) influences[v][k] = found[k];
  }
  return SkinWeights::fromInfluences(influences);
}

}  // namespace avatara::body
