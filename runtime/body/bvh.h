// BVH, the format captured motion arrives in: our own parser, because it must be fast (CMU's
// 01_01.bvh, 2,752 frames, in a few milliseconds) and strict (a bad file is an error naming its
// line, never a crash or an unbounded allocation). Any channel order, 3- and 6-channel joints
// (and other position/rotation subsets), End Site, CRLF and tabs. The writer emits the same
// channel layout, so write → read reproduces the file's values exactly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"

namespace avatara::body {

enum class BvhChannel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };
const char* toString(BvhChannel channel);

struct BvhMotion {
  Skeleton skeleton;                              // End Sites included, as joints with endSite set
  std::vector<std::vector<BvhChannel>> channels;  // per joint, in the file's order
  std::size_t frameCount = 0;
  float frameTime = 0.0f;
  std::vector<float> values;                      // frame-major, as in the file

  std::size_t channelCount() const { return frameCount ? values.size() / frameCount : 0; }
  // Poses per frame: rotations composed in channel order (R = R₁·R₂·R₃, degrees), position
  // channels replacing the offset's components, as assimp and most tools read them.
  Clip toClip(const std::string& name = {}) const;
};

struct BvhLimits {
  std::size_t maxJoints = 1024;
  std::size_t maxDepth = 128;
  std::size_t maxFrames = 10'000'000;
};

Result<BvhMotion> readBvh(const std::filesystem::path& file, const BvhLimits& limits = {});
Result<BvhMotion> parseBvh(std::string_view text, const std::string& nameForErrors, const BvhLimits& limits = {});

// Text of a BVH file; values with 9 significant digits, which read back to the same floats.
std::string formatBvh(const BvhMotion& motion);
Status writeBvh(const BvhMotion& motion, const std::filesystem::path& file);

// A clip on a skeleton as BVH: roots with 6 channels, other joints with 3, rotations as
// Z-X-Y Euler angles (the CMU order).
BvhMotion toBvh(const Skeleton& skeleton, const Clip& clip);

}  // namespace avatara::body
