// Where linear blending bends the skin hard — the underside of the chin on a head bowed 25°,
// the back of a knee in a crouch, the inside of a curled finger — the blended vertices of a
// crease pass one another and a band of triangles turns inside out: shading flips and the
// surface shows a dark fold (issue 18's "no triangle of the skin inverts"). This corrective
// runs after skinning. It watches the triangles whose corners are blended between joints (the
// only ones skinning can turn over: a triangle carried by one joint turns rigidly), compares
// each one's normal with its rest normal carried by the same bones, and where they oppose it
// smooths the skin round the crease — each vertex of an inverted triangle and its neighbours
// moved halfway toward the mean of its neighbours, a few times, until no watched triangle is
// inside out. The rest of the skin is not touched, and a pose with no crease costs one test
// per watched triangle. It is the local smoothing step of delta mush (Mancewicz et al. 2014),
// run only where skinning folded the surface.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/body/carried_triangle.h"
#include "runtime/geometry/mesh.h"

namespace avatara::body {

struct SkinWeights;

class FoldRelaxation {
 public:
  FoldRelaxation() = default;
  // For a mesh with rest positions `rest` and `triangles`, skinned by `weights`.
  FoldRelaxation(std::span<const glm::vec3> rest, std::span<const geometry::Triangle> triangles, const SkinWeights& weights);

  // `skinning`: the skinning matrices (joint · inverse bind); `positions`: the skinned mesh, in
  // place. Returns how many watched triangles are still inside out (0 unless a crease is
  // deeper than kPasses can open). Allocates nothing once it has run on a pose as creased.
  // With the skinned vertex normals (`normals`, as the skinning left them) it screens first:
  // the triangles of bones turned less than 15° against one another are passed (a blend that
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
  static constexpr float kStep = 0.5f;

 private:
  using Watched = CarriedTriangle;
  // The watched triangles of one set of bones, watched_[begin, end).
  struct Group {
    std::uint32_t begin = 0, end = 0;
    std::array<std::uint16_t, 4> joints{};
    int count = 0;
  };
  static constexpr float kStillCos = 0.96592583f;  // cos 15°
  // Whether no two of the group's bones have turned more than 15° against each other.
  static bool still(const Group& g, std::span<const glm::mat4> skinning);
  void mark(std::uint32_t vertex, std::span<const glm::vec3> positions);

  std::vector<Watched> watched_;
  std::vector<geometry::Triangle> corners_;  // watched_[i].corners, packed for the screening sweep
  std::vector<Group> groups_;
  // Each vertex's neighbours over the triangles' edges, and the watched triangles round it
  // (compressed rows: the entries of vertex v run from start[v] to start[v + 1]).
  std::vector<std::uint32_t> ringStart_, ring_, aroundStart_, around_;
  // Scratch for apply: the vertices being smoothed, and their new positions.
  std::vector<std::uint8_t> marked_;
  std::vector<std::uint32_t> region_;
  std::vector<glm::vec3> original_, smoothed_;
};

}  // namespace avatara::body
