// One frame of the whole avatar, in the paper's order: rest pose → face (muscles, jaw, lids, in
// the head's rest space) → normals → skeleton pose → skinning of the body mesh (and its
// garments), the shoulders' skin kept off their joints → the rigid meshes that ride on a joint
// (eyes, teeth). Expressions therefore ride on a moving head.
// Scratch buffers are kept between frames: evaluating allocates nothing.
#pragma once

#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/body/fold_relaxation.h"
#include "runtime/body/shoulder_volume.h"
#include "runtime/body/skin_weights.h"
#include "runtime/body/skinning.h"
#include "runtime/fwd.h"

namespace avatara::player {

class AvatarEvaluator {
 public:
  // `face` may be null (no muscle face); the body rig comes from the avatar, if it has one.
  AvatarEvaluator(const model::Avatar& avatar, const face::FaceRig* face);

  // `facePose` may be null; `joints` are model-space transforms of the rig's skeleton, or empty
  // for the rest pose.
  void evaluate(const face::FacePose* facePose, std::span<const glm::mat4> joints, model::AvatarFrame& frame);

  const body::Rig* rig() const { return rig_; }
  // Where the eyes look, as turns from straight ahead (radians; yaw toward the avatar's left,
  // pitch up). Eyeball meshes (<attach eyes="true">) turn about each eye's centre.
  void setGaze(float yaw, float pitch) { gazeYaw_ = yaw, gazePitch_ = pitch; }
  // The eyes converge on a point `distance` metres ahead rather than looking parallel (0: they
  // look parallel): each turns in by atan(half the distance between their centres / distance).
  void convergeAt(float distance);
  // Skin every vertex by linear blending, the shoulders too (which otherwise blend dual
  // quaternions): what a glTF player shows, for comparing an export with its source.
  void setLinearSkinningOnly(bool linear) { linearOnly_ = linear; }
  // How far each eye turns in toward the other, radians.
  float vergence() const { return vergence_; }
  // The turn of eyeball `side` (0 the right eye, x < 0; 1 the left) about its centre, in the
  // head's rest space: the gaze, with the vergence turning each in.
  glm::mat3 eyeTurn(int side) const;

 private:
  const model::Avatar& avatar_;
  const face::FaceRig* face_;
  const body::Rig* rig_;
  std::size_t skinMesh_ = 0;
  std::vector<std::size_t> shellMeshes_;  // per rig shell (a garment), its mesh in the frame
  std::vector<std::pair<std::size_t, std::size_t>> attached_;  // frame mesh index, joint
  struct Eyes {
    std::size_t mesh = 0;
    glm::vec3 centre[2];  // rest centres of the halves x < 0 and x ≥ 0
  };
  std::vector<Eyes> eyes_;
  float gazeYaw_ = 0.0f, gazePitch_ = 0.0f, vergence_ = 0.0f;
  bool linearOnly_ = false;
  std::vector<glm::mat4> skinMatrices_;
  // Per skinned mesh (the skin, then each shell): the vertices blended between joints, skinned
  // with dual quaternions (linear blending folds them into the joint as it bends), and those on
  // one joint, skinned by linear blending.
  struct SplitWeights {
    body::SkinWeights dual, linear;
  };
  std::vector<SplitWeights> split_;
  // Per skinned mesh, likewise: the skin over each shoulder kept off the joint (not in
  // linear-only mode, which shows what a glTF player does).
  std::vector<body::ShoulderVolume> shoulderVolumes_;
  // The skin opened where skinning folds a crease inside out (not in linear-only mode); each
  // garment vertex moves as the skin vertex it was made from (compressed rows per garment:
  // skin vertex s's garment vertices run from start[s] to start[s + 1]).
  body::FoldRelaxation folds_;
  struct ShellOfSkin {
    std::vector<std::uint32_t> start, vertices;
  };
  std::vector<ShellOfSkin> shellOfSkin_;
  void skin(const SplitWeights& weights, model::MeshFrame& mesh);
  body::SkinningPalette palette_;
  std::vector<glm::vec3> scratchPositions_, scratchNormals_;
  bool oppositesPay_ = false;  // the dual-quaternion vertices test more influences than J² pairs
};

}  // namespace avatara::player
