#include "runtime/body/skin_weights.h"

#include <algorithm>

namespace avatara::body {

SkinWeights SkinWeights::fromInfluences(const std::vector<VertexInfluences>& influences, std::uint16_t fallbackJoint) {
  SkinWeights skin;
  skin.vertexCount = influences.size();
  for (std::size_t v = 0; v < influences.size(); ++v) {
    VertexInfluences sorted = influences[v];
    std::sort(sorted.begin(), sorted.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    int count = 0;
    float sum = 0.0f;
    for (const Influence& i : sorted)
      if (i.weight > 0.0f) {
        ++count;
        sum += i.weight;
      }
    if (count == 0) {
      sorted[0] = {fallbackJoint, 1.0f};
      count = 1;
      sum = 1.0f;
    }
    Batch& batch = skin.batches[std::size_t(count - 1)];
    batch.vertices.push_back(std::uint32_t(v));
    for (int k = 0; k < count; ++k) {
      skin.maxJoint = std::max(skin.maxJoint, sorted[std::size_t(k)].joint);
      batch.joints.push_back(sorted[std::size_t(k)].joint);
      batch.weights.push_back(sorted[std::size_t(k)].weight / sum);
    }
  }
  return skin;
}

std::vector<Influence> SkinWeights::of(std::uint32_t vertex) const {
  for (std::size_t k = 0; k < batches.size(); ++k) {
    const Batch& batch = batches[k];
    auto it = std::lower_bound(batch.vertices.begin(), batch.vertices.end(), vertex);
    if (it == batch.vertices.end() || *it != vertex) continue;
    const std::size_t i = std::size_t(it - batch.vertices.begin());
    std::vector<Influence> out;
    for (std::size_t n = 0; n <= k; ++n) out.push_back({batch.joints[i * (k + 1) + n], batch.weights[i * (k + 1) + n]});
    return out;
  }
  return {};
}

}  // namespace avatara::body
