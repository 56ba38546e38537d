// Evaluates a schedule at any time t into the avatar's channels: the face pose (visemes by
// Cohen–Massaro blending, expressions by their envelopes, together in one FaceBlend), the
// skeleton pose (body motion spliced from a motion database, head nods and shakes on the rig's
// head and neck) and where the eyes look. The schedule's names — expressions, visemes, head
// actions, gaze targets — are bound to indices once, here; a frame looks nothing up by name and,
// through the overloads that fill the caller's storage, allocates nothing.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/face/face_blend.h"
#include "runtime/player/blinks.h"
#include "runtime/player/life.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/speech/viseme_track.h"
#include "runtime/fwd.h"

namespace avatara::player {

// Where the eyes look: turns from straight ahead in radians (yaw toward the avatar's left,
// pitch up).
struct Gaze {
  float yaw = 0.0f, pitch = 0.0f;
};

class SchedulePlayer {
 public:
  // `face` and `rig` may be null (no muscle face, no skeleton); both must outlive the player.
  SchedulePlayer(pipeline::Schedule schedule, const face::FaceModel* face, const body::Rig* rig);

  // The face pose at t into `pose` (its storage kept between frames).
  void facePose(double t, face::FacePose& pose) const;
  face::FacePose facePose(double t) const;
  // Easing between the schedule's gaze targets.
  Gaze gazeAt(double t) const;
  // The direction of a named gaze target (addressee, away, left, right, up, down, ...), or
  // nothing for a name the player does not know (the eyes then stay on the addressee).
  static std::optional<Gaze> gazeTarget(const std::string& name);
  // Model-space joint transforms of the rig at t (empty without a rig); `joints` keeps its storage.
  void jointsAt(double t, std::vector<glm::mat4>& joints) const;

  const pipeline::Schedule& schedule() const { return schedule_; }
  // Body motion for the performance, on `skeleton` (matched to the rig's joints by name; a
  // motion database's biped has the rig's joint names and frames). The motion's time is the
  // schedule's plus `lead`: a motion that starts preparing its first gesture before the
  // speech does.
  void setBodyMotion(body::Clip motion, const body::Skeleton& skeleton, double lead = 0.0);
  // Blinks layered under the schedule's behaviours (AU 45 of the face's knowledge; none when
  // the face has no such action unit). In start order.
  void setBlinks(std::vector<Blink> blinks);
  const std::vector<Blink>& blinks() const { return blinks_; }
  // The procedural layer under the schedule (life.h): saccades and look-aways added to the
  // schedule's gaze, accents' nods and brow raises, speech movement of the head, breathing and
  // sway. The upper lids follow the eyes' vertical gaze whether or not there is one.
  void setLife(Life life);
  const Life& life() const { return life_; }

 private:
  void addLife(double t) const;  // into pose_
  std::vector<std::size_t> actionUnitsOf(std::string_view name) const;

  pipeline::Schedule schedule_;
  speech::VisemeTrack track_;
  const face::FaceModel* face_;
  const body::Rig* rig_;
  // Bound once: per viseme id its knowledge index, per scheduled expression / head movement /
  // gaze its index, action or direction (nothing for a name the avatar does not know).
  std::vector<std::optional<std::size_t>> visemeIndex_, expressionIndex_;
  std::vector<std::vector<std::size_t>> expressionUnits_;  // an expression written as action units ("au1+au2")
  std::vector<std::optional<pipeline::HeadShape>> headShape_;
  std::vector<std::optional<Gaze>> gazeDirection_;
  int head_ = -1, neck_ = -1;
  body::Clip body_;
  double lead_ = 0.0;
  std::vector<int> bodyJoint_;  // per rig joint, its joint in body_, or −1
  std::vector<Blink> blinks_;
  std::optional<std::size_t> blinkUnit_;  // AU 45 in the bound knowledge
  std::optional<std::size_t> innerBrow_, outerBrow_;  // AU 1 and 2
  std::vector<std::size_t> eyelids_;                  // the face's eyelid channels
  Life life_;
  int spine_ = -1, chest_ = -1, claviclesLeft_ = -1, claviclesRight_ = -1;
  std::vector<glm::vec3> bodyOffset_;
  std::vector<body::JointPose> rest_;
  // Scratch, so a frame allocates nothing. A player is used from one thread at a time.
  mutable std::optional<face::FaceBlend> blend_;
  mutable speech::VisemeTrack::VisemeWeights visemeWeights_{};
  mutable std::vector<body::JointPose> pose_, motion_;
};

}  // namespace avatara::player
