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

std::pair<SkinWeights, SkinWeights> SkinWeights::split(const Pick& pick) const {
  std::pair<SkinWeights, SkinWeights> out;
  for (SkinWeights* part : {&out.first, &out.second}) part->vertexCount = vertexCount, part->maxJoint = maxJoint;
  for (std::size_t k = 0; k < batches.size(); ++k) {
    const Batch& batch = batches[k];
    const std::size_t n = k + 1;
    for (std::size_t i = 0; i < batch.vertices.size(); ++i) {
      const std::span<const std::uint16_t> joints(batch.joints.data() + i * n, n);
      const std::span<const float> weights(batch.weights.data() + i * n, n);
      Batch& to = (pick(joints, weights) ? out.first : out.second).batches[k];
      to.vertices.push_back(batch.vertices[i]);
      to.joints.insert(to.joints.end(), joints.begin(), joints.end());
      to.weights.insert(to.weights.end(), weights.begin(), weights.end());
    }
  }
  return out;
}

}  // namespace avatara::body
