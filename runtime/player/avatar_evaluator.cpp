#include "runtime/player/avatar_evaluator.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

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
  for (const body::RigidAttachment& a : rig_->attachments) {
    const std::size_t mesh = avatar.meshIndex(a.mesh).value();
    attached_.emplace_back(mesh, a.joint);
    if (!a.eyes) continue;
    // Each eyeball turns about its centre: the middle of its half's bounding box.
    const auto halves = body::eyeballs(avatar.meshAt(mesh)->mesh.positions);
    eyes_.push_back(Eyes{mesh, {halves[0].centre, halves[1].centre}});
  }
  for (const body::SkinnedShell& shell : rig_->shells) shellMeshes_.push_back(avatar.meshIndex(shell.mesh).value());
  skinMatrices_.resize(rig_->skeleton.size());
  // Dual quaternions for every vertex blended between joints: linear blending folds a blend
  // into its joint — the shoulder as the arm rises, the back of a knee in a crouch (54 of the
  // skin's triangles inside out in the boxing clip, 3 with dual quaternions). A vertex on one
  // joint turns rigidly either way, by the cheaper linear path.
  const auto pick = [](std::span<const std::uint16_t> joints, std::span<const float>) { return joints.size() >= 2; };
  auto split = [&](const body::SkinWeights& weights) {
    auto [dual, linear] = weights.split(pick);
    split_.push_back({std::move(dual), std::move(linear)});
  };
  split(rig_->weights);
  for (const body::SkinnedShell& shell : rig_->shells) split(shell.weights);
  const auto volumeOf = [&](std::size_t mesh, const body::SkinWeights& weights) {
    const geometry::Mesh& m = avatar.meshAt(mesh)->mesh;
    shoulderVolumes_.emplace_back(rig_->shoulders, rig_->inverseBind, m.positions, m.triangles, weights);
  };
  volumeOf(skinMesh_, rig_->weights);
  const geometry::Mesh& skinMesh = avatar.meshAt(skinMesh_)->mesh;
  folds_ = body::FoldRelaxation(skinMesh.positions, skinMesh.triangles, rig_->weights);
  for (const body::SkinnedShell& shell : rig_->shells) {
    ShellOfSkin& of = shellOfSkin_.emplace_back();
    of.start.assign(skinMesh.vertexCount() + 1, 0);
    for (std::uint32_t s : shell.source)
      if (s < skinMesh.vertexCount()) ++of.start[s + 1];
    for (std::size_t v = 0; v < skinMesh.vertexCount(); ++v) of.start[v + 1] += of.start[v];
    of.vertices.resize(of.start.back());
    std::vector<std::uint32_t> fill(of.start.begin(), of.start.end() - 1);
    for (std::uint32_t v = 0; v < shell.source.size(); ++v)
      if (shell.source[v] < skinMesh.vertexCount()) of.vertices[fill[shell.source[v]]++] = v;
  }
  for (std::size_t i = 0; i < rig_->shells.size(); ++i) volumeOf(shellMeshes_[i], rig_->shells[i].weights);
  std::size_t tests = 0;
  for (const SplitWeights& w : split_) tests += body::hemisphereTests(w.dual);
  oppositesPay_ = skinMatrices_.size() * skinMatrices_.size() <= tests;
}

void AvatarEvaluator::skin(const SplitWeights& weights, model::MeshFrame& mesh) {
  // From a copy: skinning in place gives the same bits but measured slower here
  // (BM_WholeAvatarFrame 325 against 181 µs), each vertex's loads waiting on the stores beside
  // them.
  scratchPositions_.assign(mesh.positions.begin(), mesh.positions.end());
  scratchNormals_.assign(mesh.normals.begin(), mesh.normals.end());
  body::SkinningJob job{skinMatrices_, &weights.linear, scratchPositions_, scratchNormals_, mesh.positions, mesh.normals, &palette_};
  job.run(body::SkinningMethod::LinearBlend);
  job.weights = &weights.dual;
  job.run(linearOnly_ ? body::SkinningMethod::LinearBlend : body::SkinningMethod::DualQuaternion);
}

void AvatarEvaluator::convergeAt(float distance) {
  vergence_ = 0.0f;
  if (distance <= 0.0f || eyes_.empty()) return;
  const Eyes& e = eyes_.front();
  vergence_ = std::atan(0.5f * (e.centre[1].x - e.centre[0].x) / distance);
}

glm::mat3 AvatarEvaluator::eyeTurn(int side) const {
  // The left eye (x > 0) turns in toward the avatar's right, the right eye toward its left.
  const float yaw = side == 0 ? gazeYaw_ + vergence_ : gazeYaw_ - vergence_;
  return glm::mat3(glm::rotate(glm::mat4(1.0f), yaw, glm::vec3(0, 1, 0)) * glm::rotate(glm::mat4(1.0f), -gazePitch_, glm::vec3(1, 0, 0)));
}

void AvatarEvaluator::evaluate(const face::FacePose* facePose, std::span<const glm::mat4> joints,
                               model::AvatarFrame& frame) {
  if (face_ && facePose) face::evaluate(avatar_, *face_, *facePose, frame);
  else model::resetToRest(avatar_, frame);
  if (!rig_ || joints.size() != rig_->skeleton.size()) return;

  if (gazeYaw_ != 0.0f || gazePitch_ != 0.0f || vergence_ != 0.0f) {
    // Turn each eyeball in the head's rest space, before it rides on the head.
    const glm::mat3 turn[2] = {eyeTurn(0), eyeTurn(1)};
    for (const Eyes& e : eyes_) {
      model::MeshFrame& m = frame.meshes[e.mesh];
      for (std::size_t v = 0; v < m.positions.size(); ++v) {
        const int side = m.positions[v].x >= 0.0f;
        const glm::vec3& c = e.centre[side];
        m.positions[v] = c + turn[side] * (m.positions[v] - c);
        m.normals[v] = turn[side] * m.normals[v];
      }
    }
  }
  for (std::size_t j = 0; j < joints.size(); ++j) skinMatrices_[j] = joints[j] * rig_->inverseBind[j];
  // Once for the skin and every garment.
  palette_.prepare(skinMatrices_, !linearOnly_, oppositesPay_);
  skin(split_[0], frame.meshes[skinMesh_]);
  // Garments: their own rest positions, the skin's weights vertex by vertex.
  for (std::size_t i = 0; i < shellMeshes_.size(); ++i) skin(split_[i + 1], frame.meshes[shellMeshes_[i]]);
  if (!linearOnly_) {
    shoulderVolumes_[0].apply(joints, frame.meshes[skinMesh_].positions);
    for (std::size_t i = 0; i < shellMeshes_.size(); ++i) shoulderVolumes_[i + 1].apply(joints, frame.meshes[shellMeshes_[i]].positions);
    // Then the creases skinning still turns inside out (the chin on a bowed head), and the
    // garments with the skin they were made from.
    const auto& skin = frame.meshes[skinMesh_].positions;
    folds_.apply(skinMatrices_, frame.meshes[skinMesh_].positions, frame.meshes[skinMesh_].normals);
    const auto moved = folds_.moved();
    const auto skinnedAt = folds_.skinnedAt();
    for (std::size_t i = 0; i < shellMeshes_.size(); ++i) {
      auto& shell = frame.meshes[shellMeshes_[i]].positions;
      const ShellOfSkin& of = shellOfSkin_[i];
      for (std::size_t k = 0; k < moved.size(); ++k) {
        const glm::vec3 move = skin[moved[k]] - skinnedAt[k];
        for (std::uint32_t n = of.start[moved[k]]; n < of.start[moved[k] + 1]; ++n) shell[of.vertices[n]] += move;
      }
    }
  }
  for (const auto& [mesh, joint] : attached_) {
    const glm::mat4& m = skinMatrices_[joint];
    const glm::mat3 r(m);
    for (auto& p : frame.meshes[mesh].positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
    for (auto& n : frame.meshes[mesh].normals) n = r * n;
  }
}

}  // namespace avatara::player
