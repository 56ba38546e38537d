// Cutting a clip into units where the body is nearly still: the mean speed of the joints
// (relative to the root, so walking along does not count as moving the arms), smoothed, has
// its local minima taken as cut points, subject to a shortest and a longest unit length.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"

namespace avatara::motiondb {

struct SegmentationOptions {
  float minSeconds = 0.5f;
  float maxSeconds = 3.0f;
  float smoothingSeconds = 0.1f;
};

// Mean speed of the pose joints relative to the root, m/s, per frame (smoothed).
std::vector<float> jointSpeed(const body::Skeleton& skeleton, const body::Clip& clip, float smoothingSeconds);

// Frame ranges [first, last] that tile the clip; consecutive units share their boundary frame.
std::vector<std::pair<std::size_t, std::size_t>> segmentAtLowSpeed(const body::Skeleton& skeleton, const body::Clip& clip,
                                                                   const SegmentationOptions& options = {});

// Gesture phases of frames [first, last] of a clip estimated from its motion, for a unit
// annotated without them: the stroke at the peak speed of the faster hand (relative to the
// root), the stroke phase where that speed stays above half its peak, preparation before and
// retraction after. Clip frames, keyed by BML sync point.
std::map<std::string, float> estimatePhases(const body::Skeleton& skeleton, const body::Clip& clip, std::size_t first,
                                            std::size_t last);

}  // namespace avatara::motiondb
