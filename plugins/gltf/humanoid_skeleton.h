// The rig's skeleton as web players, Unity's humanoid importer and VRM expect it: Mixamo / Ready
// Player Me joint names, each joint's frame turned so that its +Y runs along the bone to its
// child, and an eye joint per eyeball for gaze. The turn changes no vertex: the inverse bind
// matrices are made from the same frames, so a skin bound to them sits where the rig's does.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/fwd.h"

namespace avatara::gltf {

struct HumanoidJoint {
  std::string name;
  int parent = -1;
  glm::vec3 position{0.0f};               // rest, model space
  glm::quat orientation{1, 0, 0, 0};      // rest, model space; +Y along the bone
  std::optional<std::size_t> rigJoint;    // the rig joint it is, or none for an eye joint
};

struct HumanoidSkeleton {
  std::vector<HumanoidJoint> joints;      // parents before children
  std::vector<std::size_t> fromRig;       // rig joint → joint here
  // The eye joints, [0] right (x < 0) and [1] left, when the rig carries eyeballs.
  std::array<std::optional<std::size_t>, 2> eyes;
};

// The Mixamo name of a joint of Avatara's biped template ("upperarm_left" → "LeftArm",
// "index_end_left" → "LeftHandIndex4"); any other name is kept as it is.
std::string humanoidName(const std::string& bipedName);

// `eyeCentres` are the eyeballs' rest centres ([0] right, [1] left), if the avatar has eyes; the
// eye joints hang from the joint the eyes are attached to. The joints sit where the rig's rest
// pose puts them, or where `pose` does (model-space transforms of the rig's joints: the skin
// bound anew in that pose, as a VRM's T-pose).
HumanoidSkeleton humanoidSkeleton(const body::Rig& rig, const std::optional<std::array<glm::vec3, 2>>& eyeCentres,
                                  std::size_t eyeParentJoint, std::span<const glm::mat4> pose = {});

// Each joint's rest transform relative to its parent, as a glTF node holds it (translations in
// metres: `metresPerUnit` scales the rig's units); a root's is its model-space transform.
struct LocalTransform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1, 0, 0, 0};
};
std::vector<LocalTransform> restLocals(const HumanoidSkeleton& skeleton, float metresPerUnit);

// The rig's joints in a T-pose, model space: each arm's upper arm, forearm and hand turned to run
// straight out sideways (+x for the left), each leg's thigh and shin straight down, everything
// else carried along unchanged (the clavicles, the fingers' curl, the head).
std::vector<glm::mat4> tPose(const body::Rig& rig);

}  // namespace avatara::gltf
