#include "motiondb/clip_codec.h"

#include <xxhash.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace avatara::motiondb {

namespace {

std::int16_t quantise(float v) { return std::int16_t(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f)); }

}  // namespace

std::size_t frameBytes(const body::Skeleton& skeleton) {
  std::size_t roots = 0;
  for (const auto& j : skeleton.joints) roots += j.parent < 0;
  return roots * 12 + skeleton.size() * 8;
}

std::vector<std::byte> encodeFrames(const body::Skeleton& skeleton, const body::Clip& clip) {
  std::vector<std::byte> out(frameBytes(skeleton) * clip.frameCount());
  std::byte* p = out.data();
  for (std::size_t f = 0; f < clip.frameCount(); ++f) {
    const auto frame = clip.frame(f);
    for (std::size_t j = 0; j < skeleton.size(); ++j)
      if (skeleton.joints[j].parent < 0) {
        const float t[3] = {frame[j].translation.x, frame[j].translation.y, frame[j].translation.z};
        std::memcpy(p, t, 12);
        p += 12;
      }
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      glm::quat q = glm::normalize(frame[j].rotation);
      if (q.w < 0) q = -q;
      const std::int16_t v[4] = {quantise(q.w), quantise(q.x), quantise(q.y), quantise(q.z)};
      std::memcpy(p, v, 8);
      p += 8;
    }
  }
  return out;
}

Result<body::Clip> decodeFrames(const body::Skeleton& skeleton, std::span<const std::byte> blob, std::size_t frameCount,
                                float framesPerSecond) {
  if (blob.size() != frameBytes(skeleton) * frameCount)
    return Error{"frame data of " + std::to_string(blob.size()) + " bytes does not hold " + std::to_string(frameCount) +
                 " frames of " + std::to_string(skeleton.size()) + " joints"};
  body::Clip clip;
  clip.frameTime = 1.0f / framesPerSecond;
  clip.jointCount = skeleton.size();
  clip.poses.resize(frameCount * skeleton.size());
  const std::byte* p = blob.data();
  for (std::size_t f = 0; f < frameCount; ++f) {
    body::JointPose* frame = clip.poses.data() + f * skeleton.size();
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      frame[j].translation = skeleton.joints[j].offset;
      if (skeleton.joints[j].parent < 0) {
        float t[3];
        std::memcpy(t, p, 12);
        p += 12;
        frame[j].translation = {t[0], t[1], t[2]};
      }
    }
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      std::int16_t v[4];
      std::memcpy(v, p, 8);
      p += 8;
      frame[j].rotation = glm::normalize(glm::quat(float(v[0]), float(v[1]), float(v[2]), float(v[3])));
    }
  }
  return clip;
}

std::string encodeSkeleton(const body::Skeleton& skeleton) {
  std::ostringstream out;
  out.precision(9);
  for (const auto& j : skeleton.joints) {
    const glm::quat& q = j.restRotation;
    out << j.name << ' ' << j.parent << ' ' << j.offset.x << ' ' << j.offset.y << ' ' << j.offset.z << ' ' << q.w << ' '
        << q.x << ' ' << q.y << ' ' << q.z << ' ' << int(j.endSite) << '\n';
  }
  return out.str();
}

Result<body::Skeleton> decodeSkeleton(const std::string& text) {
  body::Skeleton skeleton;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    body::Joint j;
    int end = 0;
    if (!(fields >> j.name >> j.parent >> j.offset.x >> j.offset.y >> j.offset.z >> j.restRotation.w >> j.restRotation.x >>
          j.restRotation.y >> j.restRotation.z >> end) ||
        j.parent >= int(skeleton.size()))
      return Error{"skeleton joint " + std::to_string(skeleton.size() + 1) + " is malformed"};
    j.endSite = end != 0;
    skeleton.joints.push_back(std::move(j));
  }
  if (skeleton.joints.empty()) return Error{"the stored skeleton has no joints"};
  return skeleton;
}

std::string frameChecksum(std::span<const std::byte> blob) {
  const XXH64_hash_t h = XXH3_64bits(blob.data(), blob.size());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace avatara::motiondb
