// Evaluates a schedule (the control protocol) at any time t into what the avatar shows: the
// face pose (visemes by Cohen–Massaro blending, expressions by their envelopes, together in one
// FaceBlend) and the skeleton pose (head nods and shakes on the rig's head and neck). Gesture
// commands stay in the schedule for the motion database to realise on the body.
#pragma once

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "runtime/body/clip.h"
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
  // Body motion for the performance, on `skeleton` (matched to the rig's joints by name; a
  // motion database's biped has the rig's joint names and frames). The motion's time is the
  // schedule's plus `lead`: a motion that starts preparing its first gesture before the
  // speech does.
  void setBodyMotion(body::Clip motion, const body::Skeleton& skeleton, double lead = 0.0);

 private:
  pipeline::Schedule schedule_;
  speech::VisemeTrack track_;
  const face::FaceModel& face_;
  const body::Rig* rig_;
  int head_ = -1, neck_ = -1;
  body::Clip body_;
  double lead_ = 0.0;
  std::vector<int> bodyJoint_;  // per rig joint, its joint in body_, or −1
  std::vector<glm::vec3> bodyOffset_;
};

}  // namespace avatara::player
