#include "runtime/body/fold_relaxation.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "runtime/body/carried_triangle.h"

namespace avatara::body {

namespace {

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
    const auto carried = carryTriangle(weights, rest, t);
    if (carried && carried->strongest < 1.0f - kBlended) watched_.push_back(*carried);  // else one bone: turns rigidly
  }
  // Triangles carried by the same bones side by side, so a frame can pass over every triangle
  // of bones that have not turned against one another.
  const auto bones = [](const Watched& w) {
    std::array<std::uint16_t, 4> key{};
    key.fill(std::uint16_t(0xffff));
    for (std::size_t k = 0; k < 4; ++k)
      if (w.weights[k] > 0.0f) key[k] = w.joints[k];
    std::sort(key.begin(), key.end());
    return key;
  };
  std::stable_sort(watched_.begin(), watched_.end(), [&](const Watched& a, const Watched& b) { return bones(a) < bones(b); });
  std::array<std::uint16_t, 4> previous{};
  for (std::size_t i = 0; i < watched_.size(); ++i) {
    corners_.push_back(watched_[i].corners);
    for (std::uint32_t corner : watched_[i].corners) around.emplace_back(corner, std::uint32_t(i));
    const auto key = bones(watched_[i]);
    if (groups_.empty() || key != previous) {
      Group g;
      g.begin = std::uint32_t(i);
      for (std::uint16_t j : key)
        if (j != 0xffff) g.joints[std::size_t(g.count++)] = j;
      groups_.push_back(g);
      previous = key;
    }
    groups_.back().end = std::uint32_t(i + 1);
  }
  compress(n, edges, ringStart_, ring_);
  compress(n, around, aroundStart_, around_);
  marked_.assign(n, 0);
  // The scratch at its largest, so that no frame allocates.
  region_.reserve(n), original_.reserve(n), smoothed_.reserve(n);
}

bool FoldRelaxation::still(const Group& g, std::span<const glm::mat4> skinning) {
  // cos θ of the turn between two bones' rotations: (tr(Rₐᵀ R_b) − 1) / 2.
  for (int a = 0; a < g.count; ++a)
    for (int b = a + 1; b < g.count; ++b) {
      const glm::mat4 &ra = skinning[g.joints[std::size_t(a)]], &rb = skinning[g.joints[std::size_t(b)]];
      const float trace = glm::dot(glm::vec3(ra[0]), glm::vec3(rb[0])) + glm::dot(glm::vec3(ra[1]), glm::vec3(rb[1])) +
                          glm::dot(glm::vec3(ra[2]), glm::vec3(rb[2]));
      if (0.5f * (trace - 1.0f) < kStillCos) return false;
    }
  return true;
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

std::size_t FoldRelaxation::apply(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions,
                                  std::span<const glm::vec3> normals) {
  if (positions.size() + 1 != ringStart_.size()) return 0;
  region_.clear(), original_.clear();
  const bool screen = normals.size() == positions.size();
  for (const Group& g : groups_) {
    if (screen && still(g, skinning)) continue;
    for (std::size_t i = g.begin; i < g.end; ++i) {
      if (screen) {
        // Surely the right way out: within 60° of its corners' skinned normals (cos² 60° = ¼).
        // From the corners alone (12 bytes a triangle, not the 48 of its bones), since this
        // sweep is over every watched triangle every frame.
        const auto& [i0, i1, i2] = corners_[i];
        const glm::vec3& a = positions[i0];
        const glm::vec3 face = glm::cross(positions[i1] - a, positions[i2] - a);
        const glm::vec3 corners = normals[i0] + normals[i1] + normals[i2];
        const float d = glm::dot(face, corners);
        if (d > 0.0f && d * d > 0.25f * glm::dot(face, face) * glm::dot(corners, corners)) continue;
      }
      if (insideOut(watched_[i], skinning, positions))
        for (std::uint32_t corner : watched_[i].corners) mark(corner, positions);
    }
  }
  if (region_.empty()) return 0;

  // The crease and the ring round it, so the smoothing blends into the skin beside it.
  const std::size_t core = region_.size();
  for (std::size_t i = 0; i < core; ++i)
    for (std::uint32_t r = ringStart_[region_[i]]; r < ringStart_[region_[i] + 1]; ++r) mark(ring_[r], positions);

  std::size_t left = 0;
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
    left = 0;
    const std::size_t tested = region_.size();
    for (std::size_t i = 0; i < tested; ++i) {
      const std::uint32_t v = region_[i];
      for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a) {
        const Watched& t = watched_[around_[a]];
        const bool first = std::none_of(t.corners.begin(), t.corners.end(), [&](std::uint32_t c) { return c < v && marked_[c]; });
        if (!first || !insideOut(t, skinning, positions)) continue;
        ++left;
        for (std::uint32_t corner : t.corners) mark(corner, positions);
      }
    }
    if (left == 0) break;
  }
  for (std::uint32_t v : region_) marked_[v] = 0;
  return left;
}

}  // namespace avatara::body
