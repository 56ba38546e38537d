#include "plugins/gltf/joint_tracks.h"

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/body/rig.h"
#include "runtime/model/avatar.h"

namespace avatara::gltf {

std::optional<std::pair<std::array<glm::vec3, 2>, std::size_t>> eyesOf(const model::Avatar& avatar, const body::Rig& rig) {
  for (const body::RigidAttachment& a : rig.attachments) {
    if (!a.eyes) continue;
    const auto balls = body::eyeballs(avatar.findMesh(a.mesh)->mesh.positions);
    if (balls[0].radius <= 0.0f || balls[1].radius <= 0.0f) continue;
    return std::pair(std::array{balls[0].centre, balls[1].centre}, a.joint);
  }
  return std::nullopt;
}

HumanoidSkeleton exportedSkeleton(const model::Avatar& avatar) {
  const body::Rig& rig = *avatar.rig();
  const auto eyes = eyesOf(avatar, rig);
  return humanoidSkeleton(rig, eyes ? std::optional(eyes->first) : std::nullopt, eyes ? eyes->second : 0);
}

namespace {

// Each exported joint's model-space transform at one frame (avatar units): what moves the rig
// joint's skin moves the joint with it, and an eye joint turns about the eyeball's centre on
// the joint it hangs from.
std::vector<glm::mat4> jointGlobals(const HumanoidSkeleton& skeleton, const body::Rig& rig, const std::vector<glm::mat4>& rigJoints,
                                    const std::array<glm::mat3, 2>& eyeTurns) {
  std::vector<glm::mat4> globals(skeleton.joints.size());
  const auto skinning = [&](std::size_t rigJoint) { return rigJoints[rigJoint] * rig.inverseBind[rigJoint]; };
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const HumanoidJoint& joint = skeleton.joints[j];
    const glm::mat4 orientation = glm::mat4_cast(joint.orientation);
    const glm::mat4 rest = glm::translate(glm::mat4(1.0f), joint.position) * orientation;
    if (joint.rigJoint) {
      globals[j] = skinning(*joint.rigJoint) * rest;
      continue;
    }
    const int side = skeleton.eyes[1] == j ? 1 : 0;
    const HumanoidJoint& parent = skeleton.joints[std::size_t(joint.parent)];
    const glm::mat4 carrier = parent.rigJoint ? skinning(*parent.rigJoint) : glm::mat4(1.0f);
    globals[j] = carrier * glm::translate(glm::mat4(1.0f), joint.position) * glm::mat4(eyeTurns[std::size_t(side)]) * orientation;
  }
  return globals;
}

}  // namespace

JointTracks jointTracks(const HumanoidSkeleton& skeleton, const body::Rig& rig, float metresPerUnit, const SampledPerformance& sampled) {
  const std::size_t frames = sampled.times.size(), joints = skeleton.joints.size();
  JointTracks tracks;
  tracks.translations.assign(joints, std::vector<glm::vec3>(frames));
  tracks.rotations.assign(joints, std::vector<glm::quat>(frames));
  for (std::size_t f = 0; f < frames; ++f) {
    const auto globals = jointGlobals(skeleton, rig, sampled.joints[f], sampled.eyeTurns[f]);
    for (std::size_t j = 0; j < joints; ++j) {
      const int parent = skeleton.joints[j].parent;
      const glm::mat4 local = parent >= 0 ? glm::inverse(globals[std::size_t(parent)]) * globals[j] : globals[j];
      tracks.translations[j][f] = glm::vec3(local[3]) * metresPerUnit;
      glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(glm::normalize(glm::vec3(local[0])), glm::normalize(glm::vec3(local[1])),
                                                            glm::normalize(glm::vec3(local[2])))));
      // The shorter way from the frame before: linear interpolation of quaternions takes it.
      if (f > 0 && glm::dot(q, tracks.rotations[j][f - 1]) < 0.0f) q = -q;
      tracks.rotations[j][f] = q;
    }
  }
  return tracks;
}

}  // namespace avatara::gltf
