#include "runtime/body/shoulder_rhythm.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "runtime/core/angles.h"

namespace avatara::body {

namespace {

constexpr float kOnset = 40.0f * kDegree;     // the arm rises this far on its own
constexpr float kShare = 0.2f;                // then the clavicle takes this share of the rest
constexpr float kMostElevation = 30.0f * kDegree;

}  // namespace

ShoulderRhythm::ShoulderRhythm(const Skeleton& skeleton) {
  const char* names[2] = {"right", "left"};
  for (int s = 0; s < 2; ++s) {
    const auto clavicle = skeleton.find(std::string("clavicle_") + names[s]);
    const auto upper = skeleton.find(std::string("upperarm_") + names[s]);
    const auto fore = skeleton.find(std::string("forearm_") + names[s]);
    if (!clavicle || !upper || !fore) continue;
    if (skeleton.joints[*upper].parent != int(*clavicle) || skeleton.joints[*fore].parent != int(*upper)) continue;
    const glm::vec3 c = skeleton.joints[*upper].offset, a = skeleton.joints[*fore].offset;
    if (glm::length(c) < 1e-4f || glm::length(a) < 1e-4f) continue;
    sides_[std::size_t(s)] = {int(*clavicle), int(*upper), glm::normalize(c), glm::normalize(a)};
  }
}

float ShoulderRhythm::clavicleElevation(float elevation) {
  return std::min(kMostElevation, kShare * std::max(0.0f, elevation - kOnset));
}

bool ShoulderRhythm::moves(std::size_t joint) const {
  return std::any_of(sides_.begin(), sides_.end(),
                     [&](const Side& s) { return s.clavicle == int(joint) || s.upperArm == int(joint); });
}

void ShoulderRhythm::apply(std::span<JointPose> pose) const {
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  for (const Side& side : sides_) {
    if (side.clavicle < 0 || std::size_t(std::max(side.clavicle, side.upperArm)) >= pose.size()) continue;
    glm::quat& clavicle = pose[std::size_t(side.clavicle)].rotation;
    glm::quat& upper = pose[std::size_t(side.upperArm)].rotation;
    // The arm's direction and the clavicle's in the chest's frame.
    const glm::vec3 arm = clavicle * (upper * side.armDirection);
    const float elevation = std::acos(std::clamp(-arm.y, -1.0f, 1.0f));
    const glm::vec3 restClavicle = side.clavicleDirection, posedClavicle = clavicle * restClavicle;
    const float given = std::asin(std::clamp(posedClavicle.y, -1.0f, 1.0f)) - std::asin(std::clamp(restClavicle.y, -1.0f, 1.0f));
    const float lift = clavicleElevation(elevation) - std::max(0.0f, given);
    if (lift <= 0.0f) continue;
    const glm::vec3 axis = glm::cross(posedClavicle, up);
    if (glm::length(axis) < 1e-4f) continue;
    const glm::quat raised = glm::angleAxis(lift, glm::normalize(axis)) * clavicle;
    // The arm keeps its orientation in the chest's frame: raised · upper' = clavicle · upper.
    upper = glm::normalize(glm::inverse(raised) * clavicle * upper);
    clavicle = glm::normalize(raised);
  }
}

void poseBody(const Skeleton& skeleton, const ShoulderRhythm& rhythm, std::span<JointPose> pose, std::span<glm::mat4> model) {
  rhythm.apply(pose);
  localToModel(skeleton, pose, model);
}

}  // namespace avatara::body
