#include "motiondb/segmentation.h"

#include <algorithm>
#include <cmath>

#include "runtime/motion/point_cloud.h"

namespace avatara::motiondb {

std::vector<float> jointSpeed(const body::Skeleton& skeleton, const body::Clip& clip, float smoothingSeconds) {
  const std::vector<std::size_t> joints = motion::poseJoints(skeleton);
  const motion::PointClouds clouds = motion::pointClouds(skeleton, clip, joints);
  const std::size_t frames = clouds.frameCount(), n = clouds.pointsPerFrame;
  std::vector<float> raw(frames, 0.0f);
  if (frames < 2 || n == 0) return raw;
  for (std::size_t f = 1; f < frames; ++f) {
    const auto a = clouds.frame(f - 1), b = clouds.frame(f);
    float sum = 0;
    for (std::size_t j = 1; j < n; ++j) sum += glm::length((b[j] - b[0]) - (a[j] - a[0]));
    raw[f] = sum / float(n - 1) / clip.frameTime;
  }
  raw[0] = raw[1];
  // A centred box filter.
  const long half = std::max(0l, std::lround(smoothingSeconds / clip.frameTime / 2));
  std::vector<float> smooth(frames);
  for (long f = 0; f < long(frames); ++f) {
    float sum = 0;
    int count = 0;
    for (long g = std::max(0l, f - half); g <= std::min(long(frames) - 1, f + half); ++g) sum += raw[std::size_t(g)], ++count;
    smooth[std::size_t(f)] = sum / float(count);
  }
  return smooth;
}

std::vector<std::pair<std::size_t, std::size_t>> segmentAtLowSpeed(const body::Skeleton& skeleton, const body::Clip& clip,
                                                                   const SegmentationOptions& options) {
  const std::size_t frames = clip.frameCount();
  std::vector<std::pair<std::size_t, std::size_t>> units;
  if (frames < 2) return units;
  const std::size_t minFrames = std::max<std::size_t>(2, std::size_t(std::lround(options.minSeconds / clip.frameTime)));
  const std::size_t maxFrames = std::max(minFrames + 1, std::size_t(std::lround(options.maxSeconds / clip.frameTime)));
  const std::vector<float> speed = jointSpeed(skeleton, clip, options.smoothingSeconds);
  const auto isMinimum = [&](std::size_t f) { return f > 0 && f + 1 < frames && speed[f] <= speed[f - 1] && speed[f] <= speed[f + 1]; };

  std::size_t first = 0;
  while (frames - 1 - first > maxFrames) {
    // The slowest local minimum in the allowed range; the slowest frame there if it has none.
    std::size_t cut = 0, slowest = first + minFrames;
    for (std::size_t f = first + minFrames; f <= first + maxFrames; ++f) {
      if (isMinimum(f) && (cut == 0 || speed[f] < speed[cut])) cut = f;
      if (speed[f] < speed[slowest]) slowest = f;
    }
    if (cut == 0) cut = slowest;
    // Leave the tail long enough to be a unit of its own.
    if (frames - 1 - cut < minFrames) break;
    units.emplace_back(first, cut);
    first = cut;
  }
  // What is left, split once more at its slowest minimum if it is long enough for two.
  if (frames - 1 - first >= 2 * minFrames) {
    std::size_t cut = 0;
    for (std::size_t f = first + minFrames; f + minFrames <= frames - 1; ++f)
      if (isMinimum(f) && (cut == 0 || speed[f] < speed[cut])) cut = f;
    if (cut != 0 && speed[cut] < 0.5f * speed[(first + frames - 1) / 2] + 1e-6f) {
      units.emplace_back(first, cut);
      first = cut;
    }
  }
  units.emplace_back(first, frames - 1);
  return units;
}

std::map<std::string, float> estimatePhases(const body::Skeleton& skeleton, const body::Clip& clip, std::size_t first,
                                            std::size_t last) {
  last = std::min(last, clip.frameCount() - 1);
  std::map<std::string, float> phases;
  if (last <= first + 2) return phases;
  // The hands, or every pose joint on a skeleton without them.
  std::vector<std::size_t> joints;
  for (const char* name : {"hand_left", "hand_right"})
    if (auto j = skeleton.find(name)) joints.push_back(*j);
  if (joints.empty()) joints = motion::poseJoints(skeleton);
  std::size_t root = 0;
  while (root < skeleton.size() && skeleton.joints[root].parent >= 0) ++root;
  std::vector<std::size_t> withRoot = {root};
  withRoot.insert(withRoot.end(), joints.begin(), joints.end());
  const motion::PointClouds clouds = motion::pointClouds(skeleton, clip, withRoot);
  std::vector<float> speed(last - first + 1, 0.0f);
  for (std::size_t f = first + 1; f <= last; ++f) {
    const auto a = clouds.frame(f - 1), b = clouds.frame(f);
    for (std::size_t k = 1; k < withRoot.size(); ++k)
      speed[f - first] = std::max(speed[f - first], glm::length((b[k] - b[0]) - (a[k] - a[0])) / clip.frameTime);
  }
  speed[0] = speed[1];
  // The peak, away from the unit's ends (which belong to the transitions).
  const std::size_t n = speed.size(), margin = n / 10;
  std::size_t peak = margin;
  for (std::size_t i = margin; i + margin < n; ++i)
    if (speed[i] > speed[peak]) peak = i;
  std::size_t begin = peak, end = peak;
  while (begin > 0 && speed[begin - 1] >= 0.5f * speed[peak]) --begin;
  while (end + 1 < n && speed[end + 1] >= 0.5f * speed[peak]) ++end;
  const auto at = [&](std::size_t i) { return float(first + i); };
  phases["start"] = at(0);
  phases["ready"] = at(begin);  // no hold before the stroke, none after it
  phases["strokeStart"] = at(begin);
  phases["stroke"] = at(peak);
  phases["strokeEnd"] = at(end);
  phases["relax"] = at(end);
  phases["end"] = at(n - 1);
  return phases;
}

}  // namespace avatara::motiondb
