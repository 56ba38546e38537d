// The feature vector of a pose that the transition search indexes, as motion matching does:
// positions of the head, hands, elbows and feet and the velocities of the hands, in the frame
// of the root's floor position and heading, so the same pose anywhere in the room, facing any
// way, has the same features. Comparing features is a cheap stand-in for the point-cloud
// distance, used only to find candidates; candidates are then measured exactly.
#pragma once

#include <span>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"

namespace avatara::motiondb {

inline constexpr std::size_t kFeatureDimensions = 27;

// Frame-major, kFeatureDimensions per frame.
std::vector<float> poseFeatures(const body::Skeleton& skeleton, const body::Clip& clip);

}  // namespace avatara::motiondb
