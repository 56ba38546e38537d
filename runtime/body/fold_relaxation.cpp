#include "runtime/body/fold_relaxation.h"

#include <algorithm>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "runtime/body/carried_triangle.h"
#include "runtime/body/skin_weights.h"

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
  loose_.assign(n, 1);
  for (const geometry::Triangle& t : triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      edges.emplace_back(a, b), edges.emplace_back(b, a);
    }
    const auto carried = carryTriangle(weights, rest, t);
    if (carried && carried->strongest < 1.0f - kBlended) watched_.push_back(*carried);  // else one bone: turns rigidly
    else if (carried)
      for (std::uint32_t corner : t) loose_[corner] = 0;  // a triangle no test watches: the rebuild must not turn it over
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
  slot_.assign(n, -1);
  touched_.assign(n, 0);
  rest_.assign(rest.begin(), rest.end());
  influences_.assign(n * kMaxInfluences, Influence{});
  for (std::uint32_t v = 0; v < n; ++v) {
    auto of = weights.of(v);
    std::sort(of.begin(), of.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });  // the strongest first
    for (std::size_t i = 0; i < of.size() && i < kMaxInfluences; ++i) influences_[std::size_t(v) * kMaxInfluences + i] = of[i];
  }
  // The scratch at its largest, so that no frame allocates.
  region_.reserve(n), original_.reserve(n), smoothed_.reserve(n);
  order_.reserve(n), inner_.reserve(n), local_.reserve(n), kept_.reserve(n), edge_.reserve(n), turn_.reserve(n);
  solve_.reserve(n), neighbours_.reserve(ring_.size()), touch_.reserve(n), smoothedAt_.reserve(n);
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
  std::array<std::size_t, kStall> lately{};  // what the last kStall passes left, round robin
  lately.fill(SIZE_MAX);
  for (int pass = 0; pass < kPasses; ++pass) {
    smooth(region_, positions, false);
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
    // No fewer than kStall passes ago: a sheet dragged across, which only unfold opens.
    std::size_t& then = lately[std::size_t(pass) % kStall];
    if (left >= then) break;
    then = left;
  }
  if (left > 0) {
    // A sheet dragged across, which smoothing does not open: rebuilt, unless that leaves more
    // inside out than smoothing did.
    const std::size_t smoothedCount = region_.size(), smoothedLeft = left;
    smoothedAt_.resize(smoothedCount);
    for (std::size_t i = 0; i < smoothedCount; ++i) smoothedAt_[i] = positions[region_[i]];
    left = unfold(skinning, positions);
    if (left > 0) left = touchUp(skinning, positions);
    if (left > smoothedLeft) {
      for (std::size_t i = 0; i < region_.size(); ++i) positions[region_[i]] = i < smoothedCount ? smoothedAt_[i] : original_[i];
      left = smoothedLeft;
    }
  }
  for (std::uint32_t v : region_) marked_[v] = 0;
  return left;
}

void FoldRelaxation::smooth(std::span<const std::uint32_t> vertices, std::span<glm::vec3> positions, bool looseOnly) {
  smoothed_.resize(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::uint32_t v = vertices[i], from = ringStart_[v], to = ringStart_[v + 1];
    glm::vec3 mean(0.0f);
    for (std::uint32_t r = from; r < to; ++r) mean += positions[ring_[r]];
    smoothed_[i] = from == to ? positions[v] : positions[v] + kStep * (mean / float(to - from) - positions[v]);
  }
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (!looseOnly || loose_[vertices[i]]) positions[vertices[i]] = smoothed_[i];
}

std::size_t FoldRelaxation::unfold(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions) {
  jointTurn_.resize(skinning.size());
  for (std::size_t j = 0; j < skinning.size(); ++j) jointTurn_[j] = glm::normalize(glm::quat_cast(glm::mat3(skinning[j])));
  for (int ring = 0; ring < kUnfoldRings; ++ring) {
    const std::size_t size = region_.size();
    for (std::size_t i = 0; i < size; ++i)
      for (std::uint32_t r = ringStart_[region_[i]]; r < ringStart_[region_[i] + 1]; ++r) mark(ring_[r], positions);
  }
  // The region's connected pieces (both armpits may fold in one frame), each laid out
  // contiguously in order_ by a breadth-first walk.
  order_.clear();
  std::size_t left = 0;
  for (std::uint32_t seed : region_) {
    if (slot_[seed] >= 0) continue;
    const std::size_t begin = order_.size();
    slot_[seed] = std::int32_t(begin);
    order_.push_back(seed);
    for (std::size_t k = begin; k < order_.size(); ++k)
      for (std::uint32_t r = ringStart_[order_[k]]; r < ringStart_[order_[k] + 1]; ++r) {
        const std::uint32_t u = ring_[r];
        if (marked_[u] && slot_[u] < 0) slot_[u] = std::int32_t(order_.size()), order_.push_back(u);
      }
    left += rebuild(begin, order_.size(), skinning, positions);
  }
  for (std::uint32_t v : order_) slot_[v] = -1;
  return left;
}

std::size_t FoldRelaxation::touchUp(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions) {
  // The corners of what is still inside out, and the ring round them.
  touch_.clear();
  const auto add = [&](std::uint32_t v) {
    if (touched_[v]) return;
    touched_[v] = 1;
    touch_.push_back(v);
    mark(v, positions);
  };
  const auto insideOutAround = [&](std::size_t count, bool grow) {
    std::size_t folded = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t v = touch_[i];
      for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a) {
        const Watched& t = watched_[around_[a]];
        if (std::any_of(t.corners.begin(), t.corners.end(), [&](std::uint32_t c) { return c < v && touched_[c]; })) continue;
        if (!insideOut(t, skinning, positions)) continue;
        ++folded;
        if (grow)
          for (std::uint32_t corner : t.corners) add(corner);
      }
    }
    return folded;
  };
  for (std::size_t i = 0, count = region_.size(); i < count; ++i) {
    const std::uint32_t v = region_[i];
    for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a)
      if (insideOut(watched_[around_[a]], skinning, positions))
        for (std::uint32_t corner : watched_[around_[a]].corners) add(corner);
  }
  for (std::size_t i = 0, core = touch_.size(); i < core; ++i)
    for (std::uint32_t r = ringStart_[touch_[i]]; r < ringStart_[touch_[i] + 1]; ++r) add(ring_[r]);
  std::size_t left = insideOutAround(touch_.size(), false);
  for (int pass = 0; pass < kPasses && left > 0; ++pass) {
    smooth(touch_, positions, true);
    left = insideOutAround(touch_.size(), true);
  }
  for (std::uint32_t v : touch_) touched_[v] = 0;
  return left;
}

std::size_t FoldRelaxation::foldedAround(std::size_t begin, std::size_t end, std::span<const glm::mat4> skinning,
                                         std::span<const glm::vec3> positions) const {
  const auto isInner = [&](std::uint32_t v) { return slot_[v] >= 0 && inner_[std::size_t(slot_[v])]; };
  std::size_t folded = 0;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t v = order_[k];
    if (!inner_[k]) continue;
    for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a) {
      const Watched& t = watched_[around_[a]];
      if (std::any_of(t.corners.begin(), t.corners.end(), [&](std::uint32_t c) { return c < v && isInner(c); })) continue;
      folded += insideOut(t, skinning, positions);
    }
  }
  return folded;
}

std::size_t FoldRelaxation::rebuild(std::size_t begin, std::size_t end, std::span<const glm::mat4> skinning,
                                    std::span<glm::vec3> positions) {
  inner_.resize(end), local_.resize(end), kept_.resize(end), turn_.resize(end);
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t v = order_[k];
    inner_[k] = loose_[v];
    for (std::uint32_t r = ringStart_[v]; r < ringStart_[v + 1]; ++r) inner_[k] &= marked_[ring_[r]];
    // The vertex's turn: its bones' rotations blended by its weights (quaternions in one
    // hemisphere, as dual-quaternion skinning blends them).
    glm::quat blend(0.0f, 0.0f, 0.0f, 0.0f), first(1.0f, 0.0f, 0.0f, 0.0f);
    for (std::size_t i = 0; i < kMaxInfluences; ++i) {
      const Influence& in = influences_[std::size_t(v) * kMaxInfluences + i];
      if (in.weight <= 0.0f) continue;
      glm::quat q = jointTurn_[in.joint];
      if (i == 0) first = q;
      else if (glm::dot(first, q) < 0.0f) q = -q;
      blend += in.weight * q;
    }
    turn_[k] = glm::mat3_cast(glm::dot(blend, blend) > 0.0f ? glm::normalize(blend) : first);
    kept_[k] = local_[k] = positions[v];
  }
  // The inner vertices with their neighbours' places in the piece, packed for the sweeps, and
  // each one's share of its rest edges, turned: (1/|N|) Σⱼ ½(Rᵢ + Rⱼ)(rᵢ − rⱼ).
  solve_.clear(), neighbours_.clear(), edge_.clear();
  for (std::size_t k = begin; k < end; ++k) {
    if (!inner_[k]) continue;
    const std::uint32_t v = order_[k];
    glm::vec3 edges(0.0f);
    for (std::uint32_t r = ringStart_[v]; r < ringStart_[v + 1]; ++r) {
      const std::uint32_t u = std::uint32_t(slot_[ring_[r]]);
      neighbours_.push_back(u);
      edges += (turn_[k] + turn_[u]) * (rest_[v] - rest_[ring_[r]]);
    }
    solve_.push_back(std::uint32_t(k));
    edge_.push_back(0.5f * edges / float(ringStart_[v + 1] - ringStart_[v]));
  }
  const std::size_t before = foldedAround(begin, end, skinning, positions);
  // Gauss–Seidel, over-relaxed, of Σⱼ (pᵢ − pⱼ) = Σⱼ ½(Rᵢ + Rⱼ)(rᵢ − rⱼ) with the edge held.
  for (int sweep = 0; sweep < kUnfoldSweeps; ++sweep) {
    float most = 0.0f;
    std::size_t next = 0;
    for (std::size_t i = 0; i < solve_.size(); ++i) {
      const std::uint32_t k = solve_[i], v = order_[k];
      const std::size_t degree = ringStart_[v + 1] - ringStart_[v];
      glm::vec3 mean(0.0f);
      for (std::size_t r = 0; r < degree; ++r) mean += local_[neighbours_[next + r]];
      next += degree;
      const glm::vec3 step = kOverRelaxation * (mean / float(degree) + edge_[i] - local_[k]);
      local_[k] += step;
      most = std::max(most, glm::dot(step, step));
    }
    if (most < kSettled * kSettled) break;
  }
  for (std::size_t k = begin; k < end; ++k)
    if (inner_[k]) positions[order_[k]] = local_[k];
  const std::size_t after = foldedAround(begin, end, skinning, positions);
  if (after <= before) return after;
  for (std::size_t k = begin; k < end; ++k) positions[order_[k]] = kept_[k];
  return before;
}

}  // namespace avatara::body
