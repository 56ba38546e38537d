// What the animator is looking at and working with, beside the document: the selected muscle
// and region, the preview pose (a muscle's contraction, action units, an expression or a
// viseme — shown, never saved), and the settings of the tools. Views and tools share it.
#pragma once

#include <map>
#include <optional>
#include <string>

#include <QObject>

#include "runtime/face/face_rig.h"

namespace avatara::editor {

class AvatarDocument;

enum class BrushMode { Add, Subtract, Smooth };

struct BrushSettings {
  BrushMode mode = BrushMode::Add;
  float radius = 0.008f;    // mesh units (metres on the sample)
  float strength = 0.5f;    // weight added at the centre per dab
  float falloff = 0.5f;     // the outer fraction of the radius over which a dab fades
  bool mirrorX = true;      // paint the other side of the face too
};

class EditorState : public QObject {
  Q_OBJECT

 public:
  const std::string& selectedMuscle() const { return selectedMuscle_; }
  void selectMuscle(const std::string& name);
  const std::string& selectedRegion() const { return selectedRegion_; }
  void selectRegion(const std::string& name);
  // A jaw, an eyelid or the sphincter: what the pivot and sphincter tools edit.
  const std::string& selectedRotator() const { return selectedRotator_; }
  void selectRotator(const std::string& name);
  // A joint of the body's skeleton, whose skin weights the marker tool shows.
  const std::string& selectedJoint() const { return selectedJoint_; }
  void selectJoint(const std::string& name);

  // The preview: contraction of each previewed muscle (or a rotator's angle, radians), action-unit intensities, one
  // expression or viseme at an intensity.
  void setContraction(const std::string& muscle, float contraction);
  float contraction(const std::string& muscle) const;
  void setActionUnit(int id, float intensity);
  float actionUnit(int id) const;
  void showExpression(const std::string& name, float intensity);  // empty: none
  void showViseme(int id, float weight);                           // 0: none
  const std::string& expression() const { return expression_; }
  int viseme() const { return viseme_; }
  void clearPreview();
  // The pose all of that makes on the document's face, by the names it has now.
  face::FacePose pose(const AvatarDocument& document) const;

  bool influenceOverlay() const { return influence_; }
  void setInfluenceOverlay(bool on);
  // How deep under the skin the muscle tool puts an attachment V1 ("on bone").
  float attachmentDepth() const { return attachmentDepth_; }
  void setAttachmentDepth(float depth) { attachmentDepth_ = depth; }
  bool mirrorNewMuscles() const { return mirrorNew_; }
  void setMirrorNewMuscles(bool on) { mirrorNew_ = on; }
  BrushSettings& brush() { return brush_; }

 signals:
  void selectionChanged();
  void previewChanged();
  void overlayChanged();

 private:
  std::string selectedMuscle_, selectedRegion_, selectedRotator_, selectedJoint_;
  std::map<std::string, float> contractions_;
  std::map<int, float> actionUnits_;
  std::string expression_;
  float expressionIntensity_ = 1.0f;
  int viseme_ = 0;
  float visemeWeight_ = 1.0f;
  bool influence_ = true;
  float attachmentDepth_ = 0.012f;
  bool mirrorNew_ = true;
  BrushSettings brush_;
};

}  // namespace avatara::editor
