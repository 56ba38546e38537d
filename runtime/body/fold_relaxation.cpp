#include "runtime/body/fold_relaxation.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "runtime/body/skin_weights.h"

namespace avatara::body {

namespace {

// A triangle under a tenth of a square millimetre has no normal worth comparing.
constexpr float kLeastDoubleArea = 2e-7f;
// Corners carried this much by joints other than the triangle's first are blended.
constexpr float kBlended = 0.01f;

// Compressed rows from (row, value) pairs, each row's values sorted and unique.
void compress(std::size_t rows, std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs, std::vector<std::uint32_t>& start,
              std::vector<std::uint32_t>& values) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  start.assign(rows + 1, 0);
  values.clear();
  values.reserve(pairs.size());
  for (const auto& [row, value] : pairs) ++start[row + 1], values.push_back(value);
  for (std::size_t r = 0; r < rows; ++r) start[r + 1] += start[r];
}

}  // namespace

FoldRelaxation::FoldRelaxation(std::span<const glm::vec3> rest, std::span<const geometry::Triangle> triangles,
                               const SkinWeights& weights) {
  const std::size_t n = rest.size();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges, around;
  for (const geometry::Triangle& t : triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      edges.emplace_back(a, b), edges.emplace_back(b, a);
    }
    const glm::vec3 normal = glm::cross(rest[t[1]] - rest[t[0]], rest[t[2]] - rest[t[0]]);
    if (glm::length(normal) < kLeastDoubleArea) continue;
    // The bones that carry the triangle: its corners' weights summed, the four largest.
    std::vector<Influence> sum;
    for (std::uint32_t corner : t)
      for (const Influence& in : weights.of(corner)) {
        auto it = std::find_if(sum.begin(), sum.end(), [&](const Influence& s) { return s.joint == in.joint; });
        if (it == sum.end()) sum.push_back(in);
        else it->weight += in.weight;
      }
    std::sort(sum.begin(), sum.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    float total = 0.0f;
    for (const Influence& in : sum) total += in.weight;
    if (sum.empty() || total <= 0.0f || sum.front().weight >= (1.0f - kBlended) * total) continue;  // one bone: turns rigidly
    Watched w;
    w.corners = t;
    w.restNormal = glm::normalize(normal);
    float kept = 0.0f;
    for (std::size_t k = 0; k < sum.size() && k < 4; ++k) w.joints[k] = sum[k].joint, w.weights[k] = sum[k].weight, kept += sum[k].weight;
    for (float& x : w.weights) x /= kept;
    for (std::uint32_t corner : t) around.emplace_back(corner, std::uint32_t(watched_.size()));
    watched_.push_back(w);
  }
  compress(n, edges, ringStart_, ring_);
  compress(n, around, aroundStart_, around_);
  marked_.assign(n, 0);
  // The scratch at its largest, so that no frame allocates.
  region_.reserve(n), original_.reserve(n), smoothed_.reserve(n);
}

bool FoldRelaxation::insideOut(const Watched& t, std::span<const glm::mat4> skinning, std::span<const glm::vec3> positions) const {
  glm::vec3 expected(0.0f);
  for (std::size_t k = 0; k < 4; ++k)
    if (t.weights[k] > 0.0f) expected += t.weights[k] * (glm::mat3(skinning[t.joints[k]]) * t.restNormal);
  const glm::vec3& a = positions[t.corners[0]];
  return glm::dot(glm::cross(positions[t.corners[1]] - a, positions[t.corners[2]] - a), expected) < 0.0f;
}

std::size_t FoldRelaxation::inverted(std::span<const glm::mat4> skinning, std::span<const glm::vec3> positions) const {
  std::size_t count = 0;
  for (const Watched& t : watched_) count += insideOut(t, skinning, positions);
  return count;
}

void FoldRelaxation::mark(std::uint32_t vertex, std::span<const glm::vec3> positions) {
  if (marked_[vertex]) return;
  marked_[vertex] = 1;
  region_.push_back(vertex);
  original_.push_back(positions[vertex]);
}

std::size_t FoldRelaxation::apply(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions) {
  if (positions.size() + 1 != ringStart_.size()) return 0;
  region_.clear(), original_.clear();
  for (const Watched& t : watched_)
    if (insideOut(t, skinning, positions))
      for (std::uint32_t corner : t.corners) mark(corner, positions);
  if (region_.empty()) return 0;

  // The crease and the ring round it, so the smoothing blends into the skin beside it.
  const std::size_t core = region_.size();
  for (std::size_t i = 0; i < core; ++i)
    for (std::uint32_t r = ringStart_[region_[i]]; r < ringStart_[region_[i] + 1]; ++r) mark(ring_[r], positions);

  std::size_t still = 0;
  for (int pass = 0; pass < kPasses; ++pass) {
    smoothed_.resize(region_.size());
    for (std::size_t i = 0; i < region_.size(); ++i) {
      const std::uint32_t v = region_[i];
      const std::uint32_t from = ringStart_[v], to = ringStart_[v + 1];
      glm::vec3 mean(0.0f);
      for (std::uint32_t r = from; r < to; ++r) mean += positions[ring_[r]];
      smoothed_[i] = from == to ? positions[v] : positions[v] + kStep * (mean / float(to - from) - positions[v]);
    }
    for (std::size_t i = 0; i < region_.size(); ++i) positions[region_[i]] = smoothed_[i];
    // Still inside out? Each watched triangle round the region is tested once, at its first
    // corner in the region; the corners of one still inverted join it for the next pass.
    still = 0;
    const std::size_t tested = region_.size();
    for (std::size_t i = 0; i < tested; ++i) {
      const std::uint32_t v = region_[i];
      for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a) {
        const Watched& t = watched_[around_[a]];
        const bool first = std::none_of(t.corners.begin(), t.corners.end(), [&](std::uint32_t c) { return c < v && marked_[c]; });
        if (!first || !insideOut(t, skinning, positions)) continue;
        ++still;
        for (std::uint32_t corner : t.corners) mark(corner, positions);
      }
    }
    if (still == 0) break;
  }
  for (std::uint32_t v : region_) marked_[v] = 0;
  return still;
}

}  // namespace avatara::body
