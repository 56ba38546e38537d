#include "runtime/body/rigid_regions.h"

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>

#include "runtime/core/easing.h"

namespace avatara::body {

SkinWeights lockRegions(const SkinWeights& weights, std::span<const glm::vec3> positions, std::span<const RigidRegion> regions) {
  std::vector<VertexInfluences> influences(weights.vertexCount);
  for (std::uint32_t v = 0; v < weights.vertexCount; ++v) {
    const std::vector<Influence> own = weights.of(v);
    // The share each region takes: 1 inside, easing to 0 across its shell; the strongest wins.
    float locked = 0.0f;
    std::uint16_t joint = 0;
    for (const RigidRegion& r : regions) {
      const float d = glm::distance(positions[v], r.centre);
      const float share = d <= r.inner ? 1.0f : 1.0f - smoothstep(r.inner, r.outer, d);
      if (share > locked) locked = share, joint = r.joint;
    }
    VertexInfluences& out = influences[v];
    if (locked <= 0.0f) {
      for (std::size_t i = 0; i < own.size() && i < out.size(); ++i) out[i] = own[i];
      continue;
    }
    // Blend toward the locked joint; keep the strongest four (the joint itself among them).
    std::vector<Influence> mixed;
    for (const Influence& i : own) mixed.push_back({i.joint, i.weight * (1.0f - locked)});
    auto it = std::find_if(mixed.begin(), mixed.end(), [&](const Influence& i) { return i.joint == joint; });
    if (it != mixed.end()) it->weight += locked;
    else mixed.push_back({joint, locked});
    std::sort(mixed.begin(), mixed.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    for (std::size_t i = 0; i < mixed.size() && i < out.size(); ++i) out[i] = mixed[i];
  }
  return SkinWeights::fromInfluences(influences);
}

}  // namespace avatara::body
