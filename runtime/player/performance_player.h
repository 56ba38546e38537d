// A performance, played: one object that takes an avatar, a typed schedule and optionally a
// unit library for the gestures, and gives the evaluated frame — face pose, joints, gaze,
// skinned meshes — at any time t. `avatara say`, the bench, the editor's preview and the
// exporters all play through this. Evaluating a frame allocates nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "runtime/face/face_rig.h"
#include "runtime/player/accessory_dynamics.h"
#include "runtime/player/avatar_evaluator.h"
#include "runtime/player/body_language.h"
#include "runtime/player/schedule_player.h"
#include "runtime/fwd.h"

namespace avatara::player {

struct PerformanceOptions {
  double audioDuration = 0.0;  // the speech may run past the schedule's last command
  double tail = 0.4;           // silence after the last word, so the mouth is seen to close
  bool blinks = true;          // blink at a human rate (blinks.h), seeded
  bool life = true;            // saccades, accents, breathing and sway (life.h), seeded
  std::uint32_t seed = 1;      // of the blinks and the life layer: the same seed, the same performance
  bool linearSkinning = false; // the shoulders skinned linearly too, as a glTF player skins them
};

class PerformancePlayer {
 public:
  // `face` may be null (an avatar without a muscle face); avatar and face must outlive the player.
  PerformancePlayer(const model::Avatar& avatar, const face::FaceModel* face, pipeline::Schedule schedule,
                    const PerformanceOptions& options = {});

  // Splices the schedule's gestures from `library` onto the body. Afterwards the performance
  // begins `lead()` seconds before the speech, for the first preparation.
  Result<const BodyLanguage*> realiseGestures(const motion::UnitLibrary& library);
  const BodyLanguage* bodyLanguage() const { return body_ ? &*body_ : nullptr; }

  // The timeline, in seconds of the schedule (speech starts at 0): [begin, end].
  double lead() const { return body_ ? body_->lead : 0.0; }
  double begin() const { return -lead(); }
  double end() const { return length_; }
  double duration() const { return end() - begin(); }
  // Frame f of a recording at `fps`, and how many frames one holds (the last at or after end).
  std::size_t frameCount(double fps) const;
  double timeOfFrame(std::size_t frame, double fps) const { return begin() + double(frame) / fps; }

  // Everything the avatar shows at t, into `frame` (from model::restFrame of the avatar).
  void evaluate(double t, model::AvatarFrame& frame);
  // What the last evaluate() computed, for inspection and export.
  const face::FacePose& facePose() const { return pose_; }
  const std::vector<glm::mat4>& joints() const { return joints_; }
  Gaze gaze() const { return gaze_; }
  // How far each eye turns in toward the listener (radians; 0 without the life layer).
  float vergence() const { return evaluator_.vergence(); }
  // Each eyeball's turn about its centre at the last evaluate() (AvatarEvaluator::eyeTurn).
  glm::mat3 eyeTurn(int side) const { return evaluator_.eyeTurn(side); }

  const pipeline::Schedule& schedule() const { return channels_.schedule(); }
  const std::vector<Blink>& blinks() const { return channels_.blinks(); }
  const Life& life() const { return channels_.life(); }
  // The hair and cloth as the last evaluate() left them.
  const AccessoryDynamics& dynamics() const { return dynamics_; }

 private:
  const face::FaceModel* face_;
  SchedulePlayer channels_;
  AvatarEvaluator evaluator_;
  AccessoryDynamics dynamics_;  // hair and cloth, simulated frame after frame
  std::optional<BodyLanguage> body_;
  double length_ = 0.0;
  face::FacePose pose_;
  std::vector<glm::mat4> joints_;
  Gaze gaze_;
};

}  // namespace avatara::player
