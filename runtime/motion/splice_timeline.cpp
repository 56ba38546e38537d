#include "runtime/motion/splice_timeline.h"

#include <algorithm>
#include <cmath>

#include "runtime/core/easing.h"
#include "runtime/motion/blend.h"

namespace avatara::motion::detail {

double Segment::unitTime(double t) const {
  if (loop) {
    const double d = data->duration();
    return d > 0 ? std::fmod(std::max(0.0, t - enter), d) : 0.0;
  }
  const double tau = t < stroke ? strokeSeconds - (stroke - t) * speedUp : strokeSeconds + (t - stroke);
  return std::clamp(tau, data->seconds(enterFrame), data->duration());
}

void Timeline::add(Segment segment) {
  if (!segments_.empty()) {
    std::vector<body::JointPose> before(skeleton_.size()), incoming(skeleton_.size());
    pose(segments_.size() - 1, segment.enter, before);
    segment.data->clip.sample(float(segment.unitTime(segment.enter)), incoming);
    segment.align = rootAlignment(before, incoming);
  }
  segments_.push_back(segment);
}

void Timeline::pose(double t, std::span<body::JointPose> out) const {
  std::size_t k = 0;
  while (k + 1 < segments_.size() && segments_[k + 1].enter <= t) ++k;
  pose(k, t, out);
}

void Timeline::pose(std::size_t k, double t, std::span<body::JointPose> out) const {
  const Segment& s = segments_[k];
  s.data->clip.sample(float(s.unitTime(t)), out);
  alignPose(out, skeleton_, s.align);
  if (k == 0 || t >= s.enter + blend_) return;
  std::vector<body::JointPose> previous(out.size());
  pose(k - 1, t, previous);
  const std::vector<body::JointPose> incoming(out.begin(), out.end());
  blendPoses(previous, incoming, smoothstep(float((t - s.enter) / blend_)), out);
}

FloorTransform Timeline::rootAlignment(std::span<const body::JointPose> before, std::span<const body::JointPose> incoming) const {
  for (std::size_t j = 0; j < skeleton_.size(); ++j) {
    if (skeleton_.joints[j].parent >= 0) continue;
    const auto heading = [](const glm::quat& q) {
      const glm::vec3 f = q * glm::vec3(0, 0, 1);
      return std::atan2(f.x, f.z);
    };
    FloorTransform turn{heading(before[j].rotation) - heading(incoming[j].rotation), 0, 0};
    const glm::vec3 turned = turn.apply(incoming[j].translation);
    turn.x = before[j].translation.x - turned.x;
    turn.z = before[j].translation.z - turned.z;
    return turn;
  }
  return {};
}

body::Clip Timeline::sample(double end, float framesPerSecond) const {
  body::Clip clip;
  clip.name = "splice";
  clip.frameTime = 1.0f / framesPerSecond;
  clip.jointCount = skeleton_.size();
  const std::size_t frames = std::size_t(std::ceil(end / clip.frameTime - 1e-6)) + 1;
  clip.poses.resize(frames * clip.jointCount);
  for (std::size_t f = 0; f < frames; ++f)
    pose(double(f) * clip.frameTime, std::span<body::JointPose>(clip.poses.data() + f * clip.jointCount, clip.jointCount));
  return clip;
}

}  // namespace avatara::motion::detail
