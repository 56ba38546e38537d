// Where linear blending bends the skin hard — the underside of the chin on a head bowed 25°,
// the back of a knee in a crouch, the inside of a curled finger — the blended vertices of a
// crease pass one another and a band of triangles turns inside out: shading flips and the
// surface shows a dark fold (issue 18's "no triangle of the skin inverts"). This corrective
// runs after skinning. It watches the triangles whose corners are blended between joints (the
// only ones skinning can turn over: a triangle carried by one joint turns rigidly), compares
// each one's normal with its rest normal carried by the same bones, and where they oppose it
// smooths the skin round the crease — each vertex of an inverted triangle and its neighbours
// moved halfway toward the mean of its neighbours, a few times, until no watched triangle is
// inside out (the local smoothing step of delta mush, Mancewicz et al. 2014, run only where
// skinning folded the surface). Where smoothing stalls — a sheet of skin dragged across the
// skin it joins, the armpit's web in front of the chest as an arm reaches forward — the fold
// and the rings round it are rebuilt from their rest shape: each vertex's rest offset from its
// neighbours, turned by its bones' blended rotation, integrated with the ring held (the
// gradient-domain skinning of Weber et al. 2007, solved only there); what that leaves is
// smoothed again, alone. Where flesh presses flesh (the back of a knee in a deep crouch, the
// armpit's apex) smoothing stalls with a few triangles just past edge-on; each is turned back
// to face its way by the least move of its corners, with no rebuild (and after one, whatever it
// leaves). The rest of the skin is not touched, and a pose with no crease costs one test per
// watched triangle.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/body/carried_triangle.h"
#include "runtime/body/skin_weights.h"
#include "runtime/geometry/mesh.h"

namespace avatara::body {

struct SkinWeights;

class FoldRelaxation {
 public:
  FoldRelaxation() = default;
  // For a mesh with rest positions `rest` and `triangles`, skinned by `weights`.
  FoldRelaxation(std::span<const glm::vec3> rest, std::span<const geometry::Triangle> triangles, const SkinWeights& weights);

  // `skinning`: the skinning matrices (joint · inverse bind); `positions`: the skinned mesh, in
  // place. Returns how many triangles round what it moved are still inside out (none in any
  // frame of the sample captures and gestures). Allocates nothing once it has run on a pose as
  // creased.
  // With the skinned vertex normals (`normals`, as the skinning left them) it screens first:
  // the triangles whose corners' bones (every one carrying a corner 1 % or more) have turned
  // less than 15° against one another are passed (a blend that
  // folds a triangle over needs the bones it blends to turn far apart: about as far, in
  // radians, as the blend is wide against the bone's distance, a radian on this skin), and so
  // is a triangle facing within 60° of its corners' normals, before the full test, which blends
  // its bones' rotations.
  std::size_t apply(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions,
                    std::span<const glm::vec3> normals = {});

  // After apply: the vertices it moved, and where each was skinned (the same order), so that
  // what is made from the skin (a garment's shell) can follow it.
  std::span<const std::uint32_t> moved() const { return region_; }
  std::span<const glm::vec3> skinnedAt() const { return original_; }

  // Triangles inside out in `positions` (the same test apply makes), without changing them.
  std::size_t inverted(std::span<const glm::mat4> skinning, std::span<const glm::vec3> positions) const;

  // How many triangles it watches (for tests and benchmarks).
  std::size_t watched() const { return watched_.size(); }

  static constexpr int kPasses = 16;
  static constexpr int kStall = 4;  // passes: smoothing that has opened nothing in as many gives way to unfold
  static constexpr float kStep = 0.5f;
  // Where smoothing leaves a crease folded: the rings round it rebuilt with it, the most sweeps
  // that solve them, and their over-relaxation.
  static constexpr int kUnfoldRings = 7, kUnfoldSweeps = 100;
  static constexpr float kOverRelaxation = 1.85f;
  static constexpr float kSettled = 2e-4f;  // metres: a sweep moving no vertex farther has converged
  static constexpr int kUntanglePasses = 32;
  // Smoothing that stalls with no more than this many inside out left a pinch, which untangle
  // opens (the back of a knee in a crouch: up to 6); a sheet dragged across leaves dozens (the
  // boxing punch's armpit: 20–50), which the rebuild opens.
  static constexpr std::size_t kPinched = 8;
  static constexpr float kRightWayOut = 0.05f;  // of a triangle's rest area: what untangle gives one facing its way

 private:
  using Watched = CarriedTriangle;
  // Every bone a triangle's corners have (unused ones 0xffff).
  using Bones = std::array<std::uint16_t, 3 * kMaxInfluences>;
  // The watched triangles of one set of bones, watched_[begin, end).
  struct Group {
    std::uint32_t begin = 0, end = 0;
    Bones joints{};
    int count = 0;
  };
  static constexpr float kStillCos = 0.99144486f;  // cos 7.5°: two bones turned 15° apart
  static constexpr float kNearCos = 0.99785892f;   // cos 3.75°: 7.5° apart
  // Whether no two of the group's bones have turned more than 15° against each other this
  // frame (jointTurn_).
  bool still(const Group& g) const;
  // Watched triangle t's rest normal carried by its bones this frame, computed once a frame
  // (the smoothing, the rebuild and the untangling ask again and again).
  const glm::vec3& expected(std::uint32_t t, std::span<const glm::mat4> skinning);
  // Whether watched triangle t is inside out in `positions` (insideOut, with expected()).
  bool folded(std::uint32_t t, std::span<const glm::mat4> skinning, std::span<const glm::vec3> positions);
  void mark(std::uint32_t vertex, std::span<const glm::vec3> positions);
  // One smoothing pass: each of `vertices` moved kStep toward the mean of its neighbours (all
  // from the positions before the pass; with `looseOnly`, only the loose ones move).
  void smooth(std::span<const std::uint32_t> vertices, std::span<glm::vec3> positions, bool looseOnly);
  // Smoothing opens a crease where the skin is pinched (the chin on the throat) but not where
  // blending drags a whole sheet of it past the skin it joins: the armpit's skin carried half
  // the arm's way in front of the chest's stays folded however long it is smoothed. There the
  // fold and kUnfoldRings rings round it are rebuilt. In each connected piece every inner vertex
  // (all its neighbours in the piece) is solved, by over-relaxed Gauss–Seidel, so that its
  // edges are its rest edges turned by the blend of its bones' rotations Rᵢ (and its
  // neighbour's): Σⱼ (pᵢ − pⱼ) = Σⱼ ½(Rᵢ + Rⱼ)(rᵢ − rⱼ), the piece's edge held where skinning
  // put it; only loose vertices (loose_) are inner. A piece that comes out more folded is put
  // back as it was. Returns the watched triangles still inside out.
  std::size_t unfold(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions);
  // What the rebuild leaves inside out (a triangle or two where the bones' turns part most)
  // smoothed as a crease is, its corners and their ring alone (the loose ones). Returns what is
  // still inside out.
  std::size_t touchUp(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions);
  // What is left inside out after all that (where flesh presses flesh: the back of a knee in
  // a deep crouch, the armpit's apex; a sliver of the lips a hundredth carried by the neck)
  // turned the right way out triangle by triangle: each one's free corners moved the least
  // that gives it, facing its carried normal, a small share of its rest area (a position-based
  // constraint, projected up to kUntanglePasses times over every triangle round a free corner,
  // rigid ones included, so that none is turned over unseen). Put back if it leaves more
  // inside out. Returns what is still inside out.
  std::size_t untangle(std::span<const glm::mat4> skinning, std::span<glm::vec3> positions);
  // unfold() for the piece order_[begin, end); returns how many of its triangles are left inside out.
  std::size_t rebuild(std::size_t begin, std::size_t end, std::span<const glm::mat4> skinning, std::span<glm::vec3> positions);
  // How many watched triangles with an inner corner in the piece order_[begin, end) (the ones
  // rebuild moves) are inside out in `positions`, each counted once.
  std::size_t foldedAround(std::size_t begin, std::size_t end, std::span<const glm::mat4> skinning,
                           std::span<const glm::vec3> positions);

  std::vector<Watched> watched_;
  std::vector<geometry::Triangle> corners_;  // watched_[i].corners, packed for the screening sweep
  std::vector<Group> groups_;
  std::vector<glm::vec3> expected_;     // expected(t), valid where expectedOn_[t] is this frame_
  std::vector<std::uint32_t> expectedOn_;
  std::uint32_t frame_ = 0;             // apply's count, from 1
  // Each vertex's neighbours over the triangles' edges, and the watched triangles round it
  // (compressed rows: the entries of vertex v run from start[v] to start[v + 1]).
  std::vector<std::uint32_t> ringStart_, ring_, aroundStart_, around_;
  // Scratch for apply: the vertices being smoothed, and their new positions.
  std::vector<std::uint8_t> marked_;
  std::vector<std::uint32_t> region_;
  std::vector<glm::vec3> original_, smoothed_;
  std::vector<glm::vec3> smoothedAt_;  // the region as smoothing left it, should the rebuild do worse
  // Whether every triangle round a vertex is watched (or too small to test), so that the
  // rebuild and its touch-up may move it: one that a rigid triangle shares stays where
  // skinning put it, which is exact there.
  std::vector<std::uint8_t> loose_;
  // Scratch for unfold: the region's vertices piece by piece, each vertex's place in that order
  // (−1 outside the region), whether it is inner (every neighbour in the region), its solved
  // and its skinned position, its turned rest edges' mean and its turn.
  std::vector<std::uint32_t> order_;
  std::vector<std::int32_t> slot_;
  std::vector<std::uint8_t> inner_;
  std::vector<glm::vec3> local_, kept_, edge_;
  std::vector<glm::mat3> turn_;
  std::vector<glm::quat> jointTurn_;  // each joint's rotation this frame (apply's first step)
  std::vector<std::uint32_t> touch_;  // touchUp's vertices, and which they are
  std::vector<std::uint8_t> touched_;
  // The triangles one bone carries, 99 % or more (not watched: skinning turns them about
  // rigidly), and those round each vertex, for untangle, which may move their corners.
  std::vector<CarriedTriangle> rigid_;
  std::vector<std::uint32_t> rigidAroundStart_, rigidAround_;
  // Scratch for untangle: its triangles (watched_, then rigid_ past its end) and which they
  // are; where its free corners (touch_) were.
  std::vector<std::uint32_t> faces_;
  std::vector<std::pair<glm::vec3, float>> facing_;  // each one's carried normal (unit), its least area
  std::vector<std::uint8_t> faceSeen_;
  std::vector<glm::vec3> untangledFrom_;
  std::vector<std::uint32_t> solve_, neighbours_;  // the inner vertices' places, their neighbours'
  // The rest mesh and each vertex's influences (kMaxInfluences a vertex, the strongest first,
  // unused ones 0), for unfold.
  std::vector<glm::vec3> rest_;
  std::vector<Influence> influences_;
};

}  // namespace avatara::body
