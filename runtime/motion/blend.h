// Blending one motion into another over a transition: the incoming pose's root is carried by
// the floor alignment of the transition, then joint rotations are slerped and root positions
// interpolated with an ease-in/ease-out weight, so velocity is continuous at both ends.
#pragma once

#include <span>

#include "runtime/body/skeleton.h"
#include "runtime/motion/point_cloud.h"

namespace avatara::motion {

// Moves the roots (joints without a parent) of `pose` by `transform`.
void alignPose(std::span<body::JointPose> pose, const body::Skeleton& skeleton, const FloorTransform& transform);

// out = (1 − w)·from + w·to, per joint: lerp of translations, shortest-arc slerp of rotations.
void blendPoses(std::span<const body::JointPose> from, std::span<const body::JointPose> to, float w,
                std::span<body::JointPose> out);

}  // namespace avatara::motion
