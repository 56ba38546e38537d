// Clip frames as compact blobs: per frame, each root's translation as three float32 and every
// joint's rotation as four int16 (unit quaternion components scaled by 32767, sign chosen so
// w ≥ 0). Other joints keep the skeleton's bone offsets, so they are not stored. A 65-joint
// frame takes 532 bytes instead of 1,820; the rotation error is below 0.01°.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"

namespace avatara::motiondb {

// Bytes one encoded frame of `skeleton` takes.
std::size_t frameBytes(const body::Skeleton& skeleton);

std::vector<std::byte> encodeFrames(const body::Skeleton& skeleton, const body::Clip& clip);
// The inverse; a blob of the wrong size for `frameCount` frames is an error.
Result<body::Clip> decodeFrames(const body::Skeleton& skeleton, std::span<const std::byte> blob, std::size_t frameCount,
                                float framesPerSecond);

// XXH3-64 of a frame blob, as 16 hex digits: stored beside it, checked by every reader.
std::string frameChecksum(std::span<const std::byte> blob);

// The skeleton as text, one joint per line, and back.
std::string encodeSkeleton(const body::Skeleton& skeleton);
Result<body::Skeleton> decodeSkeleton(const std::string& text);

}  // namespace avatara::motiondb
