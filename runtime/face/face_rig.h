// A muscle layout bound to an avatar's meshes: for every muscle the vertices it reaches with
// their displacement at full contraction, for every rotator its weighted vertices per mesh.
// Evaluating a pose is then a sparse multiply-add per muscle and one turn per rotated vertex.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/face/linear_muscle.h"
#include "runtime/face/muscle_layout.h"
#include "runtime/face/rotator.h"
#include "runtime/fwd.h"

namespace avatara::face {

enum class ChannelKind { LinearMuscle, Sphincter, Jaw, Eyelid, Lip, Tongue };
inline bool isRotator(ChannelKind kind) {
  return kind == ChannelKind::Jaw || kind == ChannelKind::Eyelid || kind == ChannelKind::Lip || kind == ChannelKind::Tongue;
}

// One value per channel of the rig: a contraction in [0, 1] for muscles, an angle in radians
// for rotators.
struct FacePose {
  std::vector<float> values;
};

class FaceRig {
 public:
  static Result<FaceRig> bind(const MuscleLayout& layout, const model::Avatar& avatar);
  // Binds one linear muscle of `layout` again after its values changed, leaving the rest: an
  // editor's drag step, without binding the whole layout each time.
  Status rebindLinear(const MuscleLayout& layout, const model::Avatar& avatar, const std::string& name);

  std::size_t channelCount() const { return channels_.size(); }
  std::optional<std::size_t> channel(const std::string& name) const;
  const std::string& channelName(std::size_t channel) const { return channels_[channel].name; }
  ChannelKind channelKind(std::size_t channel) const { return channels_[channel].kind; }
  const Rotator* rotator(std::size_t channel) const;
  // What a muscle channel moves at full contraction (for an influence view); null for rotators.
  const BoundField* field(std::size_t channel) const;

  FacePose neutral() const { return FacePose{std::vector<float>(channels_.size(), 0.0f)}; }
  // Contractions into [0, 1], angles into the rotators' limits.
  void clamp(FacePose& pose) const;

  // Deforms the frame (which holds the pose-free positions): muscles first, on the face mesh,
  // then rotators, which turn the displaced skin. Normals are left to the caller.
  void apply(const FacePose& pose, model::AvatarFrame& frame) const;
  // Frame indices of the meshes this rig bends (their normals are recomputed after apply; a
  // mesh it only turns or carries whole, the teeth and the tongue, keeps turned normals).
  const std::vector<std::size_t>& meshes() const { return meshes_; }
  // Recomputes the normals of the meshes the rig bends, as computeVertexNormals over the
  // whole mesh would — to the bit — but only around the vertices the rig can move: a face moves
  // a few thousand of a body's vertices, and the rest keep their normals at rest.
  void updateNormals(model::AvatarFrame& frame) const;
  std::size_t faceMesh() const { return faceMesh_; }
  std::size_t boundVertexCount() const;

 private:
  struct Channel {
    std::string name;
    ChannelKind kind;
    std::size_t index;  // into fields_ or rotations_
  };
  std::vector<Channel> channels_;
  std::vector<BoundField> fields_;
  std::vector<Rotator> rotators_;
  struct BoundSlide {
    std::size_t mesh;
    std::vector<std::uint32_t> vertices;
    std::vector<glm::vec3> offsets;  // at the rotator's largest angle, weighted
  };
  std::vector<std::vector<BoundRotation>> rotations_;  // per rotator, per target
  std::vector<std::vector<BoundSlide>> slides_;        // per rotator
  std::vector<std::size_t> meshes_;
  std::size_t faceMesh_ = 0;

  // Per bent mesh: the vertices whose normals can change (the corners of every triangle that
  // has a vertex the rig moves), the triangles around them in the mesh's order, which of each
  // triangle's corners are among them (bits 0-2), and the normals computed at rest.
  struct NormalPatch {
    std::size_t mesh = 0;
    std::vector<std::uint32_t> vertices, triangles;
    std::vector<std::uint8_t> corners;
    std::vector<glm::vec3> rest;
  };
  std::vector<NormalPatch> patches_;
  void findNormalPatches(const model::Avatar& avatar);
};

// Rest pose, the face pose, then normals of the meshes the face moved: one evaluated frame.
void evaluate(const model::Avatar& avatar, const FaceRig& rig, const FacePose& pose, model::AvatarFrame& frame);

}  // namespace avatara::face
