#include "runtime/player/clip_player.h"

#include "runtime/body/retarget.h"
#include "runtime/body/skeleton_mapping.h"
#include "runtime/body/rig.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::player {

ClipPlayer::ClipPlayer(const model::Avatar& avatar, body::Clip clip)
    : avatar_(&avatar), clip_(std::move(clip)), evaluator_(avatar, nullptr), dynamics_(avatar), pose_(clip_.jointCount), joints_(clip_.jointCount) {}

Result<ClipPlayer> ClipPlayer::create(const model::Avatar& avatar, const io::ImportedClip& source, const std::string& clipName,
                                      const body::MappingOverrides& overrides) {
  const body::Rig* rig = avatar.rig();
  if (!rig) return errorAt(avatar.description.string(), "no part has a <skeleton> to play motion on");
  if (avatar.jointMaps().empty()) return errorAt(avatar.description.string(), "the <skeleton> names no joint-maps");
  AVATARA_TRY(maps, body::loadJointMaps(avatar.jointMaps()));
  auto capture = body::retargetCapture(source.skeleton, source.clip, rig->skeleton, maps, overrides);
  if (!capture) return errorAt(clipName, capture.error().message);
  ClipPlayer player(avatar, std::move(capture->retargeted.clip));
  player.jointMap_ = capture->reading.map.name;
  player.mappedJoints_ = capture->retargeted.mappedJoints;
  player.scale_ = capture->retargeted.scale;
  player.reading_ = std::move(capture->reading);
  return player;
}

Result<ClipPlayer> ClipPlayer::onRig(const model::Avatar& avatar, body::Clip clip) {
  const body::Rig* rig = avatar.rig();
  if (!rig) return errorAt(avatar.description.string(), "no part has a <skeleton> to play motion on");
  if (clip.jointCount != rig->skeleton.size())
    return errorAt(avatar.description.string(), "the clip has " + std::to_string(clip.jointCount) + " joints, the avatar's skeleton " +
                                                    std::to_string(rig->skeleton.size()));
  ClipPlayer player(avatar, std::move(clip));
  player.jointMap_ = "none (keyed on the avatar's skeleton)";
  player.mappedJoints_ = rig->skeleton.size();
  player.reading_.convention = "avatara gesture clip";
  player.reading_.unit = "m";
  return player;
}

geometry::Aabb ClipPlayer::extent(double from, std::size_t frames, double fps) const {
  geometry::Aabb box;
  const geometry::Aabb rest = avatar_->bounds();
  const glm::vec3 restRoot = avatar_->rig()->skeleton.joints[0].offset;
  std::vector<body::JointPose> pose(clip_.jointCount);
  for (std::size_t f = 0; f < frames; ++f) {
    clip_.sample(float(from + double(f) / fps), pose);
    const glm::vec3 moved = pose[0].translation - restRoot;
    box.extend(rest.min + moved);
    box.extend(rest.max + moved);
  }
  return box;
}

void ClipPlayer::evaluate(double t, model::AvatarFrame& frame) {
  clip_.sample(float(t), pose_);
  body::poseBody(avatar_->rig()->skeleton, avatar_->rig()->shoulders, pose_, joints_);
  evaluator_.evaluate(nullptr, joints_, frame);
  dynamics_.update(t, joints_, frame);
}

}  // namespace avatara::player
