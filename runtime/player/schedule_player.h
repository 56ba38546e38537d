// Evaluates a schedule (the control protocol) at any time t into what the avatar shows: the
// face pose (visemes by Cohen–Massaro blending, expressions by their envelopes, together in one
// FaceBlend) and the skeleton pose (head nods and shakes on the rig's head and neck). Gesture
// commands stay in the schedule for the motion database to realise on the body.
#pragma once

#include <optional>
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
  // Where the eyes look at t: turns from straight ahead in radians (yaw toward the avatar's
  // left, pitch up), easing between the schedule's gaze targets.
  struct Gaze {
    float yaw = 0.0f, pitch = 0.0f;
  };
  Gaze gazeAt(double t) const;
  // The direction of a named gaze target (addressee, away, left, right, up, down, ...), or
  // nothing for a name the player does not know (the eyes then stay on the addressee).
  static std::optional<Gaze> gazeTarget(const std::string& name);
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
