// The skin over a shoulder covers the humeral head and the deltoid, and muscle does not
// compress: as the arm turns, the flesh round the joint keeps its volume. Skinning alone loses
// it. A vertex blended between the chest and the arm (the front of the shoulder, the armpit)
// follows neither and sinks toward the joint; and where the arm rises or comes forward and
// across (a wave, a boxing guard) the deltoid's skin bunches over the joint, its area shrinking
// while it lies no farther out, so it flattens (issue 18). This corrective runs after
// skinning, in two steps:
//   1. the humeral head: no vertex the shoulder carries comes nearer the joint's centre than it
//      lay at rest — one that has is moved back out along the ray from the joint;
//   2. the muscle: the volume the skin encloses seen from the joint (geometry/cone_volume.h),
//      over the deltoid (above the upper arm's bone) and the armpit (below), is restored by
//      moving the skin outward radially, by at most kMostSwell — the deltoid bulges as it
//      shortens, as a contracting muscle does. A vertex the shoulder carries only partly takes
//      part of the swell, so the step is repeated until each half is within kRestored.
// Each vertex moves by how much the shoulder carries it and how near the joint it lies, so the
// corrective fades into the chest, the neck and the arm. A simple, two-sphere form of the
// volume-keeping corrections of Rohmer et al. 2009 and of implicit skinning (Vaillant et al. 2013).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/geometry/mesh.h"

namespace avatara::body {

class ShoulderRhythm;
struct SkinWeights;

class ShoulderVolume {
 public:
  ShoulderVolume() = default;
  // For a mesh with rest positions `rest` and `triangles`, skinned by `weights` (`inverseBind`:
  // the rig's inverse bind matrices, whose inverses place the joints in the mesh's pose;
  // `shoulders` names each side's clavicle and upper arm): the vertices near each upper arm's
  // joint that its clavicle or upper arm carry, with their rest distances, and the volumes at rest.
  ShoulderVolume(const ShoulderRhythm& shoulders, std::span<const glm::mat4> inverseBind, std::span<const glm::vec3> rest,
                 std::span<const geometry::Triangle> triangles, const SkinWeights& weights);

  // `joints`: the pose's model-space joint transforms; `positions` the skinned mesh, in place.
  // Allocates nothing.
  void apply(std::span<const glm::mat4> joints, std::span<glm::vec3> positions) const;

  // How many vertices it may move (for tests and benchmarks).
  std::size_t vertices() const { return sides_[0].vertices.size() + sides_[1].vertices.size(); }

  // Metres from the joint's centre: the whole correction within kFull, none beyond kReach.
  static constexpr float kFull = 0.06f, kReach = 0.11f;
  // The most the muscle step moves a vertex out, as a share of its distance from the joint.
  static constexpr float kMostSwell = 0.12f;
  // The muscle step stops when each half is within this share of its rest volume, or after kSwellSteps.
  static constexpr float kRestored = 0.01f;
  static constexpr int kSwellSteps = 4;

 private:
  struct Vertex {
    std::uint32_t index = 0;
    float rest = 0.0f;    // distance from the joint at rest
    float weight = 0.0f;  // the share of the correction it takes, 0..1
    float above = 0.0f;   // 1 over the bone (the deltoid's), 0 under it (the armpit's), blended between
  };
  struct Side {
    int joint = -1;  // the upper arm
    std::vector<Vertex> vertices;
    std::array<std::vector<std::uint32_t>, 2> patch;  // triangles wholly within reach: [0] above the bone, [1] below
    std::array<double, 2> restVolume{};
  };
  std::array<Side, 2> sides_;
  std::span<const geometry::Triangle> triangles_;
};

}  // namespace avatara::body
