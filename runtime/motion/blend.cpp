#include "runtime/motion/blend.h"

#include <algorithm>

namespace avatara::motion {

void alignPose(std::span<body::JointPose> pose, const body::Skeleton& skeleton, const FloorTransform& transform) {
  const glm::quat turn = transform.rotation();
  for (std::size_t j = 0; j < skeleton.size() && j < pose.size(); ++j) {
    if (skeleton.joints[j].parent >= 0) continue;
    pose[j].translation = transform.apply(pose[j].translation);
    pose[j].rotation = turn * pose[j].rotation;
  }
}

void blendPoses(std::span<const body::JointPose> from, std::span<const body::JointPose> to, float w,
                std::span<body::JointPose> out) {
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j].translation = glm::mix(from[j].translation, to[j].translation, w);
    glm::quat b = to[j].rotation;
    if (glm::dot(from[j].rotation, b) < 0.0f) b = -b;
    out[j].rotation = glm::normalize(glm::slerp(from[j].rotation, b, w));
  }
}

}  // namespace avatara::motion
