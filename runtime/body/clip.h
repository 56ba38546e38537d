// A clip: a joint pose per joint per frame at a fixed rate, sampled at any time by
// interpolating between frames (slerp for rotations, lerp for translations).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "runtime/body/skeleton.h"

namespace avatara::body {

struct Clip {
  std::string name;
  float frameTime = 1.0f / 30.0f;  // seconds per frame
  std::size_t jointCount = 0;
  std::vector<JointPose> poses;    // frame-major: poses[frame * jointCount + joint]

  std::size_t frameCount() const { return jointCount ? poses.size() / jointCount : 0; }
  float duration() const { return frameCount() > 1 ? float(frameCount() - 1) * frameTime : 0.0f; }
  std::span<const JointPose> frame(std::size_t f) const { return {poses.data() + f * jointCount, jointCount}; }

  // The pose at time t (clamped to the clip), into `out` (jointCount entries).
  void sample(float t, std::span<JointPose> out) const;
  // The same motion at another frame rate.
  Clip resampled(float framesPerSecond) const;
};

}  // namespace avatara::body
