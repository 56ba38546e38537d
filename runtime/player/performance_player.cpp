#include "runtime/player/performance_player.h"

#include <algorithm>
#include <cmath>

#include "runtime/body/rig.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::player {

PerformancePlayer::PerformancePlayer(const model::Avatar& avatar, const face::FaceModel* face, pipeline::Schedule schedule,
                                     const PerformanceOptions& options)
    : face_(face),
      channels_(std::move(schedule), face, avatar.rig()),
      evaluator_(avatar, face ? &face->rig : nullptr),
      dynamics_(avatar),
      length_(std::max(channels_.schedule().duration, options.audioDuration) + options.tail) {
  if (face_) pose_ = face_->rig.neutral();
  // With the life layer the eyes converge on a listener about a metre ahead (1.6° each on the
  // sample) rather than looking parallel.
  if (options.life) evaluator_.convergeAt(1.0f);
  evaluator_.setLinearSkinningOnly(options.linearSkinning);
  if (const body::Rig* rig = avatar.rig()) joints_.reserve(rig->skeleton.size());
  // From well before the speech (a gesture's preparation may lead it) to the end.
  std::vector<double> lookAways;
  if (options.life && channels_.schedule().life) {
    channels_.setLife(Life::plan(channels_.schedule(), -3.0, length_, LifeOptions{.seed = options.seed}));
    for (const Saccade& s : channels_.life().saccades())
      if (s.lookAway) lookAways.push_back(s.start);
  }
  if (options.blinks && channels_.schedule().blinks)
    channels_.setBlinks(planBlinks(channels_.schedule(), -3.0, length_, BlinkOptions{.seed = options.seed}, lookAways));
}

Result<const BodyLanguage*> PerformancePlayer::realiseGestures(const motion::UnitLibrary& library) {
  AVATARA_TRY(realised, player::realiseGestures(library, channels_.schedule(), length_));
  body_ = std::move(realised);
  channels_.setBodyMotion(body_->splice.clip, body_->skeleton, body_->lead);
  return &*body_;
}

std::size_t PerformancePlayer::frameCount(double fps) const {
  // Frames at begin, begin + 1/fps, ... up to the first at or past the end; the recording then
  // lasts frameCount / fps, and the sound is cut or padded to that (plugins/ffmpeg/ffmpeg_video.h).
  return std::size_t(std::ceil(duration() * fps - 1e-9));
}

void PerformancePlayer::evaluate(double t, model::AvatarFrame& frame) {
  if (face_) channels_.facePose(t, pose_);
  channels_.jointsAt(t, joints_);
  gaze_ = channels_.gazeAt(t);
  evaluator_.setGaze(gaze_.yaw, gaze_.pitch);
  evaluator_.evaluate(face_ ? &pose_ : nullptr, joints_, frame);
  dynamics_.update(t, joints_, frame);
}

}  // namespace avatara::player
