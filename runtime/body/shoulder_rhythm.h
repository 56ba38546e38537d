// The scapulohumeral rhythm: a person raising an arm does not turn it at the shoulder joint
// alone — past the first 30–40° the shoulder girdle rises and turns with it, about one degree
// for every two to three of the arm (Inman et al. 1944; Ludewig et al. 2009 measure 6–11° of
// clavicle elevation at 90° of arm elevation). Gestures are keyed, and captures often retargeted,
// with the arm alone; turned at one joint, the skin over it folds into the joint and the
// deltoid vanishes into the chest (issue 18). This adds the clavicle's share to any pose and
// turns the upper arm back by as much, so the arm keeps the direction and twist it was given
// and only the shoulder rises under it.
#pragma once

#include <array>
#include <span>

#include <glm/vec3.hpp>

#include "runtime/body/skeleton.h"

namespace avatara::body {

class ShoulderRhythm {
 public:
  ShoulderRhythm() = default;
  // Finds clavicle_*, upperarm_* and forearm_* in `skeleton`; a side without them is left as
  // posed.
  explicit ShoulderRhythm(const Skeleton& skeleton);

  // The clavicle's elevation for an arm raised `elevation` radians from hanging straight down:
  // none below 40°, then a fifth of the rest, up to 30°.
  static float clavicleElevation(float elevation);

  // Whether `joint` is one of the girdles' clavicles or upper arms this rhythm moves.
  bool moves(std::size_t joint) const;
  // The joints of side 0 (right) or 1 (left), or -1 where the skeleton lacks that side.
  int clavicle(int side) const { return sides_[std::size_t(side)].clavicle; }
  int upperArm(int side) const { return sides_[std::size_t(side)].upperArm; }
  // Which way side 0's or 1's upper arm runs at rest (from its joint to the forearm's), in model
  // space; zero where the skeleton lacks that side.
  glm::vec3 restArmDirection(int side) const { return sides_[std::size_t(side)].armDirection; }

  // Raises each clavicle by its share of the arm's elevation less what the pose already gives
  // it, and turns the upper arm back by the same, in place.
  void apply(std::span<JointPose> pose) const;

 private:
  struct Side {
    int clavicle = -1, upperArm = -1;
    glm::vec3 clavicleDirection{0.0f};  // at rest, in the clavicle's parent's frame (rest rotations are identity)
    glm::vec3 armDirection{0.0f};       // the upper arm at rest, likewise
  };
  std::array<Side, 2> sides_;
};

// The rig's pose in model space, as every player gives it to the evaluator: the shoulder
// rhythm applied to `pose`, then forward kinematics.
void poseBody(const Skeleton& skeleton, const ShoulderRhythm& rhythm, std::span<JointPose> pose, std::span<glm::mat4> model);

}  // namespace avatara::body
