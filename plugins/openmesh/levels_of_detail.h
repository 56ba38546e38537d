// Levels of detail made with OpenMesh's quadric decimation: each mesh an avatar draws at more
// than a thousand triangles is simplified to a share of its triangles, keeping what the eye
// and the face's motion depend on, and everything tied to its vertices is carried over
// (runtime/model/level_of_detail.h).
#pragma once

#include <span>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/geometry/mesh.h"
#include "runtime/model/avatar.h"

namespace avatara::plugins {

// What a simplification must respect beyond the shape, per vertex of the mesh (either may be empty).
struct SimplificationGuide {
  std::vector<bool> pinned;   // kept where it is (a landmark's vertex)
  std::vector<float> strain;  // how much the face's motion strains the surface there (see makeLevel)
  std::vector<bool> opened;   // on an edge only because hidden triangles were taken away: not kept
};

// Collapses edges until about `triangles` remain. Kept vertices stay where they are (each
// collapse moves a vertex onto a neighbour), so the level's vertices are the original's. It never
// moves a vertex of the mesh's boundary (a hem, an open rim) unless that edge was only opened by
// taking hidden triangles away, of a UV seam (the texture would tear) or one pinned. Each
// collapse's quadric error is scaled by 1 + 40 × strain, so the places the face's motion tears
// (the lips where they part, the lids' edges) go last. No collapse turns a triangle against the
// original surface at its corners, turns its normal by more than 45° or leaves a sliver. Corner
// texture coordinates are carried.
Result<geometry::Mesh> simplify(const geometry::Mesh& mesh, std::size_t triangles, const SimplificationGuide& guide = {});

// The avatar at one level: every mesh of at least kLeastSimplified triangles that the
// mass-spring model does not move simplified to `share` of its triangles, spent where it shows:
// the triangles a garment hides (the skin under a shirt, trousers under its tail) are dropped
// first. Share 1 is the avatar itself.
inline constexpr std::size_t kLeastSimplified = 1000;
Result<model::Avatar> makeLevel(const model::Avatar& avatar, float share);

// The levels of model::kLevelShares, finest first.
Result<std::vector<model::Avatar>> makeLevels(const model::Avatar& avatar);

}  // namespace avatara::plugins
