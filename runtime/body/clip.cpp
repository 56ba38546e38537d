#include "runtime/body/clip.h"

#include <algorithm>
#include <cmath>

namespace avatara::body {

void Clip::sample(float t, std::span<JointPose> out) const {
  const std::size_t frames = frameCount();
  if (frames == 0) return;
  const float position = std::clamp(t / frameTime, 0.0f, float(frames - 1));
  const std::size_t a = std::min(std::size_t(position), frames - 1);
  const std::size_t b = std::min(a + 1, frames - 1);
  const float w = position - float(a);
  const auto fa = frame(a), fb = frame(b);
  for (std::size_t j = 0; j < jointCount; ++j) {
    out[j].translation = glm::mix(fa[j].translation, fb[j].translation, w);
    out[j].rotation = glm::slerp(fa[j].rotation, fb[j].rotation, w);  // takes the short way
  }
}

Clip Clip::resampled(float framesPerSecond) const {
  Clip out;
  out.name = name;
  out.jointCount = jointCount;
  out.frameTime = 1.0f / framesPerSecond;
  const std::size_t frames = std::size_t(std::floor(duration() * framesPerSecond + 1e-4f)) + 1;
  out.poses.resize(frames * jointCount);
  for (std::size_t f = 0; f < frames; ++f)
    sample(float(f) * out.frameTime, std::span<JointPose>(out.poses.data() + f * jointCount, jointCount));
  return out;
}

}  // namespace avatara::body
