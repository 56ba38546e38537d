#include "runtime/face/face_blend.h"

#include <algorithm>

namespace avatara::face {

FaceBlend::FaceBlend(const FaceRig& rig, const BoundKnowledge& knowledge)
    : rig_(rig), knowledge_(knowledge), actionUnits_(knowledge.actionUnitCount(), 0.0f), channels_(rig.channelCount(), 0.0f) {}

void FaceBlend::clear() {
  std::fill(actionUnits_.begin(), actionUnits_.end(), 0.0f);
  std::fill(channels_.begin(), channels_.end(), 0.0f);
}

void FaceBlend::addActionUnits(const ActionUnitWeights& weights, float scale) {
  for (const auto& [id, w] : weights)
    if (const auto index = knowledge_.actionUnit(id)) actionUnits_[*index] += w * scale;
}

void FaceBlend::addExpression(std::size_t index, float intensity) {
  for (const BoundKnowledge::Term& t : knowledge_.expressionUnits(index)) actionUnits_[t.index] += t.value * intensity;
}

void FaceBlend::addViseme(std::size_t index, float weight) {
  for (const BoundKnowledge::Term& t : knowledge_.visemeUnits(index)) actionUnits_[t.index] += t.value * weight;
  for (const BoundKnowledge::Term& t : knowledge_.visemeChannels(index)) channels_[t.index] += t.value * weight;
}

void FaceBlend::addChannel(std::size_t channel, float value) { channels_[channel] += value; }

void FaceBlend::pose(FacePose& pose) const {
  pose.values.assign(channels_.begin(), channels_.end());
  for (std::size_t au = 0; au < actionUnits_.size(); ++au) {
    if (actionUnits_[au] == 0.0f) continue;
    // An action unit's own intensity saturates at 1: blending two expressions that both smile
    // does not pull harder than a full smile.
    const float level = std::clamp(actionUnits_[au], 0.0f, 1.0f);
    for (const BoundKnowledge::Term& t : knowledge_.actionUnitChannels(au)) pose.values[t.index] += t.value * level;
  }
  rig_.clamp(pose);
}

FacePose FaceBlend::pose() const {
  FacePose p;
  pose(p);
  return p;
}

}  // namespace avatara::face
