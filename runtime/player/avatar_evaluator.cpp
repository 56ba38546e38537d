#include "runtime/player/avatar_evaluator.h"

#include <algorithm>

#include "runtime/body/rig.h"
#include "runtime/body/skinning.h"
#include "runtime/face/face_rig.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::player {

AvatarEvaluator::AvatarEvaluator(const model::Avatar& avatar, const face::FaceRig* face)
    : avatar_(avatar), face_(face), rig_(avatar.rig()) {
  if (!rig_) return;
  // The description reader checked that these meshes exist.
  skinMesh_ = avatar.meshIndex(rig_->mesh).value();
  for (const body::RigidAttachment& a : rig_->attachments) attached_.emplace_back(avatar.meshIndex(a.mesh).value(), a.joint);
  skinMatrices_.resize(rig_->skeleton.size());
}

void AvatarEvaluator::evaluate(const face::FacePose* facePose, std::span<const glm::mat4> joints,
                               model::AvatarFrame& frame) {
  if (face_ && facePose) face::evaluate(avatar_, *face_, *facePose, frame);
  else model::evaluate(avatar_, frame);
  if (!rig_ || joints.size() != rig_->skeleton.size()) return;

  for (std::size_t j = 0; j < joints.size(); ++j) skinMatrices_[j] = joints[j] * rig_->inverseBind[j];
  model::MeshFrame& skin = frame.meshes[skinMesh_];
  scratchPositions_.assign(skin.positions.begin(), skin.positions.end());
  scratchNormals_.assign(skin.normals.begin(), skin.normals.end());
  const body::SkinningJob job{skinMatrices_, &rig_->weights, scratchPositions_, scratchNormals_, skin.positions, skin.normals};
  job.run();
  for (const auto& [mesh, joint] : attached_) {
    const glm::mat4& m = skinMatrices_[joint];
    const glm::mat3 r(m);
    for (auto& p : frame.meshes[mesh].positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
    for (auto& n : frame.meshes[mesh].normals) n = r * n;
  }
}

}  // namespace avatara::player
