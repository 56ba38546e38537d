// A sampled performance as the exported skeleton's joint motion: each joint's transform
// relative to its parent (glTF node space, metres), frame by frame — what the .glb's animation
// stores, and what a web player streamed a sentence at a time (the live-help page) applies to
// the same file's nodes.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "plugins/gltf/humanoid_skeleton.h"
#include "plugins/gltf/performance_animation.h"
#include "runtime/fwd.h"

namespace avatara::gltf {

struct JointTracks {
  std::vector<std::vector<glm::vec3>> translations;  // [joint][frame]
  std::vector<std::vector<glm::quat>> rotations;     // [joint][frame], each the shorter way from the one before
};

// The eyeball centres ([0] right, [1] left) and the rig joint they ride on, from the avatar's
// `eyes` attachment; none when it has no eyes.
std::optional<std::pair<std::array<glm::vec3, 2>, std::size_t>> eyesOf(const model::Avatar& avatar, const body::Rig& rig);

// The skeleton writeGlb exports for a plain (non-VRM) .glb of the avatar.
HumanoidSkeleton exportedSkeleton(const model::Avatar& avatar);

JointTracks jointTracks(const HumanoidSkeleton& skeleton, const body::Rig& rig, float metresPerUnit, const SampledPerformance& sampled);

}  // namespace avatara::gltf
