#include "runtime/body/envelope_weights.h"

#include "runtime/core/angles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include <glm/geometric.hpp>

#include "runtime/geometry/segment.h"

namespace avatara::body {

namespace {

// A vertex seeds its branch when every link of another lies this much farther than its own.
constexpr float kSeedMargin = 1.5f;

std::vector<glm::vec3> worldPositions(const Skeleton& skeleton) {
  std::vector<glm::vec3> world(skeleton.size());
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const int parent = skeleton.joints[i].parent;
    world[i] = (parent < 0 ? glm::vec3(0.0f) : world[std::size_t(parent)]) + skeleton.joints[i].offset;
  }
  return world;
}

// Joints apart along the skeleton, between every pair (a skeleton has tens of joints).
std::vector<std::vector<int>> skeletalHops(const Skeleton& skeleton) {
  const std::size_t n = skeleton.size();
  std::vector<std::vector<int>> hops(n, std::vector<int>(n, 0));
  std::vector<int> depth(n, 0);
  for (std::size_t i = 0; i < n; ++i) depth[i] = skeleton.joints[i].parent < 0 ? 0 : depth[std::size_t(skeleton.joints[i].parent)] + 1;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      int x = int(a), y = int(b), steps = 0;
      while (x != y && x >= 0 && y >= 0) {
        if (depth[std::size_t(x)] >= depth[std::size_t(y)]) x = skeleton.joints[std::size_t(x)].parent;
        else y = skeleton.joints[std::size_t(y)].parent;
        ++steps;
      }
      hops[a][b] = hops[b][a] = x == y ? steps : int(n);  // different roots: never near
    }
  return hops;
}

}  // namespace

float Envelope::distance(const glm::vec3& p) const { return geometry::distanceToSegment(p, start, end); }

float Envelope::weight(const glm::vec3& p) const {
  const float d = distance(p);
  if (d <= inner) return 1.0f;
  if (d >= outer) return 0.0f;
  return 0.5f + 0.5f * std::cos(kPiF * (d - inner) / (outer - inner));
}

std::vector<Envelope> fitEnvelopes(const Skeleton& skeleton, std::span<const glm::vec3> positions,
                                   std::span<const geometry::Triangle> triangles, const EnvelopeOptions& options) {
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
  // Radii from the skin each link is nearest to: the median distance by area.
  const std::vector<float> area = triangles.empty() ? std::vector<float>(positions.size(), 1.0f) : geometry::vertexAreas(positions, triangles);
  std::vector<std::vector<std::pair<float, float>>> nearest(envelopes.size());  // distance, area
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const glm::vec3& p = positions[v];
    std::size_t best = 0;
    float bestDistance = std::numeric_limits<float>::max();
    for (std::size_t e = 0; e < envelopes.size(); ++e) {
      const float d = envelopes[e].distance(p);
      if (d < bestDistance) {
        bestDistance = d;
        best = e;
      }
    }
    if (!envelopes.empty() && area[v] > 0.0f) nearest[best].emplace_back(bestDistance, area[v]);
  }
  for (std::size_t e = 0; e < envelopes.size(); ++e) {
    auto& d = nearest[e];
    float typical = glm::length(envelopes[e].end - envelopes[e].start) * 0.25f;
    if (!d.empty()) typical = std::max(geometry::weightedMedian(d), 1e-4f);
    envelopes[e].inner = options.innerScale * typical;
    envelopes[e].outer = options.outerScale * typical;
  }
  return envelopes;
}

SkinWeights envelopeWeights(const Skeleton& skeleton, const std::vector<Envelope>& envelopes,
                            std::span<const glm::vec3> positions, std::span<const geometry::Triangle> triangles,
                            const EnvelopeOptions& options) {
  const std::size_t links = envelopes.size();
  std::vector<VertexInfluences> influences(positions.size());
  if (links == 0) return SkinWeights::fromInfluences(influences);

  // Which links may share a vertex: one and its ancestors or descendants, a few joints apart.
  // Never two branches (the fingers, the legs, the neck and a clavicle).
  const std::vector<std::vector<int>> hops = skeletalHops(skeleton);
  const auto ancestorOf = [&](std::size_t a, std::size_t b) {  // joint a on the way from b to the root
    for (int j = int(b); j >= 0; j = skeleton.joints[std::size_t(j)].parent)
      if (std::size_t(j) == a) return true;
    return false;
  };
  std::vector<std::vector<char>> kin(links, std::vector<char>(links, 0));
  for (std::size_t a = 0; a < links; ++a)
    for (std::size_t b = 0; b < links; ++b) {
      const std::size_t ja = envelopes[a].joint, jb = envelopes[b].joint;
      kin[a][b] = ja < hops.size() && jb < hops.size() && hops[ja][jb] <= options.skeletalReach &&
                  (ancestorOf(ja, jb) || ancestorOf(jb, ja));
    }

  std::vector<float> distances(positions.size() * links);
  std::vector<std::uint32_t> label(positions.size(), 0);
  for (std::size_t v = 0; v < positions.size(); ++v) {
    float* d = &distances[v * links];
    for (std::size_t e = 0; e < links; ++e) {
      d[e] = envelopes[e].distance(positions[v]);
      if (d[e] < d[label[v]]) label[v] = std::uint32_t(e);
    }
  }

  // Which branch a vertex belongs to, by the surface: a vertex clearly nearest one link (every
  // link of another branch is half as far again) is a seed, and every other takes the link of
  // the seed nearest it across the skin. The side of a finger that lies against the next one
  // is nearer the next one's bone in space, but nearer its own finger's skin over the surface.
  if (!triangles.empty()) {
    std::vector<float> reached(positions.size(), std::numeric_limits<float>::infinity());
    using Entry = std::pair<float, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (std::size_t v = 0; v < positions.size(); ++v) {
      const float* d = &distances[v * links];
      bool clear = true;
      for (std::size_t e = 0; e < links && clear; ++e) clear = kin[label[v]][e] || d[e] >= kSeedMargin * d[label[v]];
      if (clear) reached[v] = 0.0f, open.push({0.0f, std::uint32_t(v)});
    }
    std::vector<std::vector<std::uint32_t>> around(positions.size());
    for (const geometry::Triangle& t : triangles)
      if (t[0] < positions.size() && t[1] < positions.size() && t[2] < positions.size())
        for (int k = 0; k < 3; ++k) around[t[std::size_t(k)]].push_back(t[std::size_t((k + 1) % 3)]), around[t[std::size_t((k + 1) % 3)]].push_back(t[std::size_t(k)]);
    while (!open.empty()) {
      const auto [at, v] = open.top();
      open.pop();
      if (at > reached[v]) continue;
      for (std::uint32_t n : around[v]) {
        const float to = at + glm::distance(positions[v], positions[n]);
        if (to >= reached[n]) continue;
        reached[n] = to;
        // The seed's branch; within it, the link this vertex is nearest.
        std::uint32_t best = label[v];
        for (std::size_t e = 0; e < links; ++e)
          if (kin[label[v]][e] && distances[n * links + e] < distances[n * links + best]) best = std::uint32_t(e);
        label[n] = best;
        open.push({to, n});
      }
    }
  }

  std::vector<Influence> found;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const float* d = &distances[v * links];
    const std::size_t nearest = label[v];
    // Candidates: kin of the vertex's link that hold it and are about as near.
    found.clear();
    const float reach = d[nearest] * (1.0f + options.competition) + 1e-4f;
    for (std::size_t e = 0; e < links; ++e) {
      if (d[e] > reach || !kin[nearest][e]) continue;
      const float w = envelopes[e].weight(positions[v]);
      if (w > 0.0f) found.push_back({envelopes[e].joint, w});
    }
    if (found.empty()) found.push_back({envelopes[nearest].joint, 1.0f});
    std::sort(found.begin(), found.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    for (std::size_t k = 0; k < found.size() && k < std::size_t(kMaxInfluences); ++k) influences[v][k] = found[k];
  }
  return SkinWeights::fromInfluences(influences);
}

}  // namespace avatara::body
