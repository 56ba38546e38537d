// A spoken performance sampled for a glTF animation: at every frame the rig's joints, the turn
// of each eyeball and the morph-target weights that show the face (through the channel targets,
// morph_targets.h), with the words and visemes on the same clock. The clock starts when the
// performance does — `lead` seconds before the speech when the body prepares a gesture — and
// the WAV written beside the file is padded by the same lead, so a player starts both at 0.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "plugins/gltf/morph_targets.h"
#include "runtime/face/face_rig.h"
#include "runtime/fwd.h"

namespace avatara::gltf {

struct TimedMark {
  std::string text;    // the word, or the viseme's Oculus name ("PP", "aa", "sil")
  int viseme = 0;      // the knowledge base's viseme (1..20; 0 for a word or the neutral mouth)
  double start = 0.0, end = 0.0;  // seconds on the animation's clock
};

struct SampledPerformance {
  std::string name = "speech";
  double fps = 30.0;
  double lead = 0.0;                               // the animation's time when the speech starts
  std::string audio;                               // the WAV beside the file (its name), if any
  std::vector<float> times;                        // seconds, from 0
  std::vector<std::vector<glm::mat4>> joints;      // per frame: the rig's model-space joints (avatar units)
  std::vector<std::array<glm::mat3, 2>> eyeTurns;  // per frame: each eyeball's turn (AvatarEvaluator::eyeTurn)
  std::vector<face::FacePose> poses;               // per frame: the face the player evaluated
  std::vector<std::vector<float>> weights;         // per frame: every baked target's weight
  std::vector<TimedMark> words, visemes;
};

// Samples the performance at `fps` from its begin to its end (the last frame at or past it).
// `face` may be null (no weights then); `baked` must be of the same avatar and face.
SampledPerformance samplePerformance(const model::Avatar& avatar, player::PerformancePlayer& performance, const face::FaceModel* face,
                                     const BakedTargets& baked, double fps, const Progress& progress = {});

// How far the blended targets stray from the muscle face over the performance's frames (rest
// space, no body): the largest vertex error of each frame, in millimetres, in frame order.
std::vector<double> faceErrorPerFrame(const model::Avatar& avatar, const face::FaceModel& face, const BakedTargets& baked,
                                      const SampledPerformance& sampled);

}  // namespace avatara::gltf
