// What a viewer would notice in each frame of a performance, measured so that tests, users and
// their plots read the same numbers (`avatara say|play --metrics FILE.json`,
// docs/performance-metrics.md): how far the lips and each eyelid are open, how far each eyeball
// has strayed from where the head carries it, where the eyes look and how far a blink has
// closed the lids. Lengths in metres, in the head's own frame, so a nod does not change them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/body/carried_triangle.h"
#include "runtime/player/blinks.h"
#include "runtime/player/schedule_player.h"
#include "runtime/fwd.h"

namespace avatara::player {

class PerformancePlayer;

struct FrameMetrics {
  double time = 0.0;
  std::optional<float> lipGap, lipWidth;  // between the lip centres, between the mouth corners
  std::optional<float> eyelidGapLeft, eyelidGapRight;
  // How far each eyeball's centre is from where the head carries it ([0] right, [1] left).
  std::array<std::optional<float>, 2> eyeballOffset;
  float gazeYaw = 0.0f, gazePitch = 0.0f;  // radians
  float blink = 0.0f;                      // how far a planned blink has the lids down, 0..1
  // Each shoulder's volume relative to rest ([0] right, [1] left): the skin within 10 cm of the
  // shoulder joint at rest on the arm's side, as the volume it encloses seen from the joint
  // (geometry/cone_volume.h), the smaller of the halves above the bone (the deltoid) and below.
  std::array<std::optional<float>, 2> shoulderVolume;
  // While a blink has the lids fully down: the eyeball vertices no closed lid covers — with no
  // skin in front of them along the head's forward axis. Nothing on other frames.
  std::optional<std::size_t> exposedEyeball;
  // Triangles of the skin turned inside out: the posed normal against the rest normal carried
  // by the triangle's bones (its vertices' skin weights, averaged). 0 when the rig is sound.
  std::optional<std::size_t> invertedTriangles;
  // How high the head joint and the skeleton's root (the hips) are above the floor (y = 0):
  // a retarget that lays the avatar down or stands it on its head shows here.
  std::optional<float> headHeight, hipsHeight;
};

class PerformanceMetrics {
 public:
  // Finds the landmarks, the head joint and the eyes of `avatar` once; what it lacks is left
  // out of every frame's measures.
  explicit PerformanceMetrics(const model::Avatar& avatar);

  // Measures a frame evaluated at t, posed by the rig's model-space `joints` (as a player gives
  // them), with the eyes at `gaze` and these blinks planned.
  void record(double t, const model::AvatarFrame& frame, std::span<const glm::mat4> joints, Gaze gaze = {},
              std::span<const Blink> blinks = {});
  // The frame `player` evaluated last, at t.
  void record(double t, const PerformancePlayer& player, const model::AvatarFrame& frame);

  const std::vector<FrameMetrics>& frames() const { return frames_; }
  // {"units", "fps", "frames": [...], "blinks": [...], "summary": {...}}; `blinks` as recorded.
  std::string json(double fps, std::span<const Blink> blinks = {}) const;

 private:
  struct Landmark {
    std::size_t mesh = 0;
    std::size_t vertex = 0;
  };
  std::optional<Landmark> find(const std::string& name) const;

  const model::Avatar& avatar_;
  std::optional<Landmark> upperLip_, lowerLip_, cornerLeft_, cornerRight_;
  std::optional<Landmark> upperLidLeft_, lowerLidLeft_, upperLidRight_, lowerLidRight_;
  int head_ = -1, root_ = -1;
  float restHeadAboveHips_ = 0.0f;
  std::optional<std::size_t> eyesMesh_;
  std::array<std::vector<std::size_t>, 2> eyeVertices_;  // each eyeball's vertices, [0] right
  std::array<glm::vec3, 2> eyeCentre_{};                 // at rest
  std::vector<std::uint32_t> lidPatch_;                  // skin triangles over the eyes at rest
  std::size_t exposedEyeball(const model::AvatarFrame& frame, const glm::mat4& headMotion) const;
  // The shoulders: the upper arm joint per side, the skin round it and its volume at rest.
  std::optional<std::size_t> skin_;
  std::array<int, 2> upperArm_{-1, -1}, forearm_{-1, -1};
  std::array<std::array<std::vector<std::uint32_t>, 2>, 2> shoulderPatch_;  // [side][above, below]
  std::array<std::array<double, 2>, 2> restShoulderVolume_{};
  std::array<std::optional<float>, 2> shoulderVolumes(const model::AvatarFrame& frame, std::span<const glm::mat4> joints) const;
  // Per skin triangle with a normal: its rest normal and the bones that carry it.
  std::vector<body::CarriedTriangle> carried_;
  std::optional<std::size_t> invertedTriangles(const model::AvatarFrame& frame, std::span<const glm::mat4> joints) const;
  std::vector<FrameMetrics> frames_;
};

}  // namespace avatara::player
