// A face pose under construction: action-unit intensities and direct channel values add up, and
// the pose is clamped once at the end, so a smile and a viseme can share the mouth. Works on a
// BoundKnowledge by index; its arrays are sized once, so blending a frame allocates nothing.
#pragma once

#include <vector>

#include "runtime/face/bound_knowledge.h"
#include "runtime/face/face_knowledge.h"
#include "runtime/face/face_rig.h"

namespace avatara::face {

class FaceBlend {
 public:
  FaceBlend(const FaceRig& rig, const BoundKnowledge& knowledge);

  void clear();
  // By FACS number, for authored lists (`avatara face --au 12:0.8`); unknown numbers are skipped.
  void addActionUnits(const ActionUnitWeights& weights, float scale = 1.0f);
  // By index into the bound knowledge (BoundKnowledge::actionUnit), for a frame's hot path.
  void addActionUnit(std::size_t index, float intensity) { actionUnits_[index] += intensity; }
  void addExpression(std::size_t index, float intensity = 1.0f);
  void addViseme(std::size_t index, float weight = 1.0f);
  // A channel's value in the rig's units (a contraction, or radians for a rotator).
  void addChannel(std::size_t channel, float value);

  // Into `pose`, which keeps its storage between frames.
  void pose(FacePose& pose) const;
  FacePose pose() const;

 private:
  const FaceRig& rig_;
  const BoundKnowledge& knowledge_;
  std::vector<float> actionUnits_;  // intensity per action unit
  std::vector<float> channels_;     // direct values per channel
};

}  // namespace avatara::face
