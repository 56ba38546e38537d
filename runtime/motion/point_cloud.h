// Poses as point clouds, and the distance between two stretches of motion the way Kovar,
// Gleicher and Pighin's motion graphs measure it: the weighted squared distance between the
// joint positions of k frames of one clip and k frames of another, after the rigid 2D
// alignment (a turn about the vertical and a shift on the floor) that makes them closest.
// The alignment has a closed form, so a distance costs one pass over the points.
#pragma once

#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "runtime/fwd.h"

namespace avatara::motion {

// A turn by `theta` about +y, then a shift by (x, z) on the floor.
struct FloorTransform {
  float theta = 0.0f, x = 0.0f, z = 0.0f;

  glm::quat rotation() const;
  glm::vec3 apply(const glm::vec3& p) const;
  // This transform after `first`: p ↦ this(first(p)).
  FloorTransform after(const FloorTransform& first) const;
};

// The joints whose positions describe a body pose: every joint but the fingers' (they are short
// and would only add noise). Bone tips count: the top of the head is what shows a nod, since
// the head joint itself sits at the pivot.
std::vector<std::size_t> poseJoints(const body::Skeleton& skeleton);

// Model-space positions of `joints` for every frame of a clip, frame-major.
struct PointClouds {
  std::size_t pointsPerFrame = 0;
  std::vector<glm::vec3> points;
  // Per frame, what a window's alignment needs from one cloud alone: Σx, Σz, Σ(x² + z²), Σy².
  // A window adds up k of them, and only the cross terms need a pass over its points. (Not
  // running sums over the clip: their differences lose digits that decide local minima where
  // the distance is nearly flat.)
  struct Sums {
    double x = 0, z = 0, floor = 0, height = 0;
  };
  std::vector<Sums> frameSums;

  std::size_t frameCount() const { return pointsPerFrame ? points.size() / pointsPerFrame : 0; }
  std::span<const glm::vec3> frame(std::size_t f) const { return {points.data() + f * pointsPerFrame, pointsPerFrame}; }
};

PointClouds pointClouds(const body::Skeleton& skeleton, const body::Clip& clip, std::span<const std::size_t> joints);

struct Alignment {
  FloorTransform transform;  // takes b's points onto a's
  float distance = 0.0f;     // root-mean-square distance of the aligned points, metres
};

// Frames [i, i + k) of `a` against frames [j, j + k) of `b` (both must exist).
Alignment alignWindows(const PointClouds& a, std::size_t i, const PointClouds& b, std::size_t j, std::size_t k);

}  // namespace avatara::motion
