#include "runtime/body/fold_relaxation.h"

#include <algorithm>
#include <cmath>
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
    else if (carried) {
      rigid_.push_back(*carried);
      for (std::uint32_t corner : t) loose_[corner] = 0;  // a triangle no test watches: the rebuild must not turn it over
    }
  }
  // Triangles carried by the same bones side by side, so a frame can pass over every triangle
  // of bones that have not turned against one another. Every bone any corner has, not only
  // the four the triangle's normal is carried by: a knuckle's corner carried a tenth by the
  // forearm turns over with the wrist while the hand and fingers stay still.
  const auto bones = [&](const Watched& w) {
    Bones key{};
    key.fill(std::uint16_t(0xffff));
    std::size_t count = 0;
    for (std::uint32_t corner : w.corners)
      for (const Influence& in : weights.of(corner))
        if (in.weight >= kBlended && std::find(key.begin(), key.begin() + count, in.joint) == key.begin() + count)
          key[count++] = in.joint;
    std::sort(key.begin(), key.end());
    return key;
  };
  std::vector<std::pair<Bones, Watched>> keyed;
  keyed.reserve(watched_.size());
  for (const Watched& w : watched_) keyed.emplace_back(bones(w), w);
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    const auto& [key, w] = keyed[i];
    watched_[i] = w;
    corners_.push_back(w.corners);
    for (std::uint32_t corner : w.corners) around.emplace_back(corner, std::uint32_t(i));
    if (groups_.empty() || key != keyed[i - 1].first) {
      Group g;
      g.begin = std::uint32_t(i);
      for (std::uint16_t j : key)
        if (j != 0xffff) g.joints[std::size_t(g.count++)] = j;
      groups_.push_back(g);
    }
    groups_.back().end = std::uint32_t(i + 1);
  }
  compress(n, edges, ringStart_, ring_);
  compress(n, around, aroundStart_, around_);
  around.clear();
  for (std::size_t i = 0; i < rigid_.size(); ++i)
    for (std::uint32_t corner : rigid_[i].corners) around.emplace_back(corner, std::uint32_t(i));
  compress(n, around, rigidAroundStart_, rigidAround_);
  marked_.assign(n, 0);
  slot_.assign(n, -1);
  touched_.assign(n, 0);
  expected_.resize(watched_.size()), expectedOn_.assign(watched_.size(), 0);
  faceSeen_.assign(watched_.size() + rigid_.size(), 0);
  faces_.reserve(watched_.size() + rigid_.size()), facing_.reserve(faces_.capacity()), untangledFrom_.reserve(n);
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

bool FoldRelaxation::still(const Group& g) const {
  // Two rotations turn θ apart where |qₐ · q_b| = cos θ/2. Each bone within half the limit of
  // the first is enough (one test a bone, most groups); failing that, pair by pair.
  const glm::quat& first = jointTurn_[g.joints[0]];
  bool near = true;
  for (int k = 1; k < g.count && near; ++k) near = std::abs(glm::dot(first, jointTurn_[g.joints[std::size_t(k)]])) >= kNearCos;
  if (near) return true;
  for (int a = 0; a < g.count; ++a)
    for (int b = a + 1; b < g.count; ++b)
      if (std::abs(glm::dot(jointTurn_[g.joints[std::size_t(a)]], jointTurn_[g.joints[std::size_t(b)]])) < kStillCos) return false;
  return true;
}

std::size_t FoldRelaxation::inverted(std::span<const glm::mat4> skinning, std::span<const glm::vec3> positions) const {
  std::size_t count = 0;
  for (const Watched& t : watched_) count += insideOut(t, skinning, positions);
  return count;
}

const glm::vec3& FoldRelaxation::expected(std::uint32_t t, std::span<const glm::mat4> skinning) {
  if (expectedOn_[t] != frame_) expectedOn_[t] = frame_, expected_[t] = expectedNormal(watched_[t], skinning);
  return expected_[t];
}

bool FoldRelaxation::folded(std::uint32_t t, std::span<const glm::mat4> skinning, std::span<const glm::vec3> positions) {
  const auto& [i0, i1, i2] = watched_[t].corners;
  return glm::dot(glm::cross(positions[i1] - positions[i0], positions[i2] - positions[i0]), expected(t, skinning)) < 0.0f;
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
  if (++frame_ == 0) std::fill(expectedOn_.begin(), expectedOn_.end(), 0), frame_ = 1;  // after 2³² frames
  jointTurn_.resize(skinning.size());
  for (std::size_t j = 0; j < skinning.size(); ++j) jointTurn_[j] = glm::normalize(glm::quat_cast(glm::mat3(skinning[j])));
  const bool screen = normals.size() == positions.size();
  for (const Group& g : groups_) {
    if (screen && still(g)) continue;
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
      if (folded(std::uint32_t(i), skinning, positions))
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
        if (!first || !folded(around_[a], skinning, positions)) continue;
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
    const std::size_t smoothedCount = region_.size(), smoothedLeft = left;
    smoothedAt_.resize(smoothedCount);
    for (std::size_t i = 0; i < smoothedCount; ++i) smoothedAt_[i] = positions[region_[i]];
    const auto backToSmoothed = [&] {
      for (std::size_t i = 0; i < region_.size(); ++i) positions[region_[i]] = i < smoothedCount ? smoothedAt_[i] : original_[i];
      left = smoothedLeft;
    };
    // A few left where flesh presses flesh (the back of a knee in a crouch): untangled, if that
    // opens them all, without rebuilding a thousand vertices round them.
    if (left <= kPinched && (left = untangle(skinning, positions)) > 0) backToSmoothed();
    if (left > 0) {
      // A sheet dragged across, which smoothing does not open: rebuilt, unless that leaves more
      // inside out than smoothing did; what the rebuild leaves is untangled.
      left = unfold(skinning, positions);
      if (left > 0) left = touchUp(skinning, positions);
      if (left > smoothedLeft) backToSmoothed();
      if (left > 0) left = untangle(skinning, positions);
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
    std::size_t left = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t v = touch_[i];
      for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a) {
        const Watched& t = watched_[around_[a]];
        if (std::any_of(t.corners.begin(), t.corners.end(), [&](std::uint32_t c) { return c < v && touched_[c]; })) continue;
        if (!folded(around_[a], skinning, positions)) continue;
        ++left;
        if (grow)
          for (std::uint32_t corner : t.corners) add(corner);
      }
    }
    return left;
  };
  for (std::size_t i = 0, count = region_.size(); i < count; ++i) {
    const std::uint32_t v = region_[i];
    for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a)
      if (folded(around_[a], skinning, positions))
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
                                         std::span<const glm::vec3> positions) {
  const auto isInner = [&](std::uint32_t v) { return slot_[v] >= 0 && inner_[std::size_t(slot_[v])]; };
  std::size_t count = 0;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t v = order_[k];
    if (!inner_[k]) continue;
    for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a) {
      const Watched& t = watched_[around_[a]];
      if (std::any_of(t.corners.begin(), t.corners.end(), [&](std::uint32_t c) { return c < v && isInner(c); })) continue;
      count += folded(around_[a], skinning, positions);
    }
  }
  return count;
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

std::size_t FoldRelaxation::untangle(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions) {
  // Triangle f of faces_ is watched_[f], or rigid_[f − watched_.size()].
  const auto triangle = [&](std::uint32_t f) -> const CarriedTriangle& {
    return f < watched_.size() ? watched_[f] : rigid_[f - watched_.size()];
  };
  // Each with the way it should face (its rest normal carried by its bones: fixed this frame)
  // and the least area it should show that way, a share of its rest area.
  const auto face = [&](std::uint32_t f) {
    if (faceSeen_[f]) return;
    faceSeen_[f] = 1;
    const CarriedTriangle& t = triangle(f);
    const glm::vec3 e = f < watched_.size() ? expected(f, skinning) : expectedNormal(t, skinning);
    if (glm::dot(e, e) < 1e-12f) return;  // its bones turned opposite ways: no side to face
    const auto& [i0, i1, i2] = t.corners;
    faces_.push_back(f);
    facing_.emplace_back(glm::normalize(e), kRightWayOut * glm::length(glm::cross(rest_[i1] - rest_[i0], rest_[i2] - rest_[i0])));
  };
  // A corner set free, with the triangles round it (the rigid ones too: moving a corner they
  // share could turn them over, and so they hold it).
  const auto free = [&](std::uint32_t v) {
    if (touched_[v]) return;
    touched_[v] = 1;
    touch_.push_back(v);
    untangledFrom_.push_back(positions[v]);
    mark(v, positions);
    for (std::uint32_t a = aroundStart_[v]; a < aroundStart_[v + 1]; ++a) face(around_[a]);
    for (std::uint32_t a = rigidAroundStart_[v]; a < rigidAroundStart_[v + 1]; ++a) face(std::uint32_t(watched_.size()) + rigidAround_[a]);
  };
  touch_.clear(), faces_.clear(), facing_.clear(), untangledFrom_.clear();
  for (std::size_t i = 0, count = region_.size(); i < count; ++i)
    for (std::uint32_t a = aroundStart_[region_[i]]; a < aroundStart_[region_[i] + 1]; ++a) {
      if (folded(around_[a], skinning, positions))
        for (std::uint32_t corner : watched_[around_[a]].corners) free(corner);
    }
  const auto area = [&](std::size_t i) {
    const auto& [i0, i1, i2] = triangle(faces_[i]).corners;
    return glm::dot(glm::cross(positions[i1] - positions[i0], positions[i2] - positions[i0]), facing_[i].first);
  };
  const auto insideOutCount = [&] {
    std::size_t count = 0;
    for (std::size_t i = 0; i < faces_.size(); ++i) count += area(i) < 0.0f;
    return count;
  };
  const std::size_t before = insideOutCount();
  for (int pass = 0; pass < kUntanglePasses; ++pass) {
    bool short_ = false;
    for (std::size_t i = 0, count = faces_.size(); i < count; ++i) {
      const auto [e, target] = facing_[i];  // a copy: free() below may grow facing_
      const auto& [i0, i1, i2] = triangle(faces_[i]).corners;
      glm::vec3 &a = positions[i0], &b = positions[i1], &c = positions[i2];
      const float now = glm::dot(glm::cross(b - a, c - a), e);
      if (now >= target) continue;
      short_ = true;
      // The least move of its free corners that raises its area to the target, to first order:
      // ∂area/∂a = e × (c − b), and round (each corner across its opposite edge, in the plane
      // facing e). A corner of a triangle still inside out is set free with the triangles
      // round it, as the smoothing grows.
      if (now < 0.0f)
        for (std::uint32_t corner : {i0, i1, i2}) free(corner);
      const glm::vec3 ga = touched_[i0] ? glm::cross(e, c - b) : glm::vec3(0.0f);
      const glm::vec3 gb = touched_[i1] ? glm::cross(e, a - c) : glm::vec3(0.0f);
      const glm::vec3 gc = touched_[i2] ? glm::cross(e, b - a) : glm::vec3(0.0f);
      const float norm = glm::dot(ga, ga) + glm::dot(gb, gb) + glm::dot(gc, gc);
      if (norm < 1e-14f) continue;
      const float step = (target - now) / norm;
      a += step * ga, b += step * gb, c += step * gc;
    }
    if (!short_) break;
  }
  std::size_t left = insideOutCount();
  if (left > before) {  // not untangled but moved on: put back
    for (std::size_t i = 0; i < touch_.size(); ++i) positions[touch_[i]] = untangledFrom_[i];
    left = before;
  }
  for (std::uint32_t f : faces_) faceSeen_[f] = 0;
  for (std::uint32_t v : touch_) touched_[v] = 0;
  return left;
}

}  // namespace avatara::body
