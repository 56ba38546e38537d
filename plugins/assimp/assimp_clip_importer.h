// Clips from the formats assimp reads (FBX, glTF, Collada, ... and BVH): the scene's node tree
// as a skeleton (rest transforms from the nodes), its first animation sampled at the rate of
// its keys into the runtime's Clip, ready for retargeting like a BVH capture.
#pragma once

#include <filesystem>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"

namespace avatara::plugins {

struct ImportedClip {
  body::Skeleton skeleton;
  body::Clip clip;
};

Result<ImportedClip> readClip(const std::filesystem::path& file);

}  // namespace avatara::plugins
