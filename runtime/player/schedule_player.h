// Evaluates a schedule (the control protocol) at any time t into what the avatar shows: the
// face pose (visemes by Cohen–Massaro blending, expressions by their envelopes, together in one
// FaceBlend) and the skeleton pose (head nods and shakes on the rig's head and neck). Gesture
// commands stay in the schedule for the motion database to realise on the body.
#pragma once

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "runtime/face/face_rig.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/speech/viseme_track.h"

namespace avatara::face {
struct FaceModel;
}
namespace avatara::body {
struct Rig;
}

namespace avatara::player {

class SchedulePlayer {
 public:
  SchedulePlayer(pipeline::Schedule schedule, const face::FaceModel& face, const body::Rig* rig);

  face::FacePose facePose(double t) const;
  // Model-space joint transforms of the rig at t (empty without a rig).
  void jointsAt(double t, std::vector<glm::mat4>& joints) const;
  const pipeline::Schedule& schedule() const { return schedule_; }

 private:
  pipeline::Schedule schedule_;
  speech::VisemeTrack track_;
  const face::FaceModel& face_;
  const body::Rig* rig_;
  int head_ = -1, neck_ = -1;
};

}  // namespace avatara::player
