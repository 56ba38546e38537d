// A captured clip played on an avatar: retargeted onto the avatar's biped with the joint map
// its description names (chosen by the clip's joint names, or its limbs read from the hierarchy:
// body/skeleton_mapping.h), sampled at any time t into the
// skinned frame, with the extent the body sweeps so a camera can frame the whole performance.
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton_mapping.h"
#include "runtime/geometry/aabb.h"
#include "runtime/io/clip_importer.h"
#include "runtime/player/accessory_dynamics.h"
#include "runtime/player/avatar_evaluator.h"
#include "runtime/fwd.h"

namespace avatara::player {

class ClipPlayer {
 public:
  // Errors name the avatar (no skeleton, no joint maps) or the clip (no map names its joints).
  static Result<ClipPlayer> create(const model::Avatar& avatar, const io::ImportedClip& source, const std::string& clipName,
                                   const body::MappingOverrides& overrides = {});
  // A clip already on the avatar's skeleton (a gesture clip keyed on its biped): nothing to
  // retarget. The error names the avatar when it has no skeleton or the clip another one.
  static Result<ClipPlayer> onRig(const model::Avatar& avatar, body::Clip clip);

  const body::Clip& clip() const { return clip_; }  // on the avatar's skeleton
  double duration() const { return double(clip_.duration()); }
  const std::string& jointMap() const { return jointMap_; }
  std::size_t mappedJoints() const { return mappedJoints_; }
  float scale() const { return scale_; }
  // How the capture's skeleton was read: convention, up axis, unit, the joints left over.
  const body::SkeletonReading& reading() const { return reading_; }

  // The avatar's rest bounds carried along the root's path over `frames` frames from `from`.
  geometry::Aabb extent(double from, std::size_t frames, double fps) const;
  void evaluate(double t, model::AvatarFrame& frame);
  // The rig's model-space joint transforms the last evaluate() posed.
  const std::vector<glm::mat4>& joints() const { return joints_; }
  // The hair and cloth as the last evaluate() left them.
  const AccessoryDynamics& dynamics() const { return dynamics_; }

 private:
  ClipPlayer(const model::Avatar& avatar, body::Clip clip);
  const model::Avatar* avatar_;
  body::Clip clip_;
  std::string jointMap_;
  std::size_t mappedJoints_ = 0;
  float scale_ = 1.0f;
  body::SkeletonReading reading_;
  AvatarEvaluator evaluator_;
  AccessoryDynamics dynamics_;  // hair and cloth, simulated frame after frame
  std::vector<body::JointPose> pose_;
  std::vector<glm::mat4> joints_;
};

}  // namespace avatara::player
