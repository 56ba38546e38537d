#include "editor/editor_state.h"

#include "editor/document/avatar_document.h"
#include "runtime/face/face_blend.h"

namespace avatara::editor {

void EditorState::selectMuscle(const std::string& name) {
  if (name == selectedMuscle_) return;
  selectedMuscle_ = name;
  emit selectionChanged();
  emit overlayChanged();
}

void EditorState::selectRegion(const std::string& name) {
  if (name == selectedRegion_) return;
  selectedRegion_ = name;
  emit selectionChanged();
}

void EditorState::selectRotator(const std::string& name) {
  if (name == selectedRotator_) return;
  selectedRotator_ = name;
  emit selectionChanged();
}

void EditorState::selectJoint(const std::string& name) {
  if (name == selectedJoint_) return;
  selectedJoint_ = name;
  emit selectionChanged();
}

void EditorState::setContraction(const std::string& muscle, float contraction) {
  if (contraction == 0.0f) contractions_.erase(muscle);
  else contractions_[muscle] = contraction;
  emit previewChanged();
}

float EditorState::contraction(const std::string& muscle) const {
  const auto it = contractions_.find(muscle);
  return it == contractions_.end() ? 0.0f : it->second;
}

void EditorState::setActionUnit(int id, float intensity) {
  if (intensity == 0.0f) actionUnits_.erase(id);
  else actionUnits_[id] = intensity;
  emit previewChanged();
}

float EditorState::actionUnit(int id) const {
  const auto it = actionUnits_.find(id);
  return it == actionUnits_.end() ? 0.0f : it->second;
}

void EditorState::showExpression(const std::string& name, float intensity) {
  expression_ = name;
  expressionIntensity_ = intensity;
  emit previewChanged();
}

void EditorState::showViseme(int id, float weight) {
  viseme_ = id;
  visemeWeight_ = weight;
  emit previewChanged();
}

void EditorState::clearPreview() {
  contractions_.clear();
  actionUnits_.clear();
  expression_.clear();
  viseme_ = 0;
  emit previewChanged();
}

void EditorState::setInfluenceOverlay(bool on) {
  influence_ = on;
  emit overlayChanged();
}

face::FacePose EditorState::pose(const AvatarDocument& document) const {
  const face::FaceModel& face = document.face();
  face::FaceBlend blend(face.rig, face.bound);
  blend.addActionUnits(actionUnits_);
  if (!expression_.empty())
    if (auto index = face.bound.expression(expression_)) blend.addExpression(*index, expressionIntensity_);
  if (viseme_ > 0)
    if (auto index = face.bound.viseme(viseme_)) blend.addViseme(*index, visemeWeight_);
  for (const auto& [name, value] : contractions_) {
    // A muscle previewed with mirroring contracts with its partner, as an expression would.
    if (auto channel = face.rig.channel(name)) blend.addChannel(*channel, value);
    if (const auto* spec = document.findLinear(name); spec && !spec->mirror.empty())
      if (auto partner = face.rig.channel(spec->mirror)) blend.addChannel(*partner, value);
  }
  return blend.pose();
}

}  // namespace avatara::editor
