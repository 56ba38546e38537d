// The muscles dock: the list of muscles, and the selected one's values — Ω, Rs, Rf, K typed or
// stepped (checked as they are typed: a value the runtime would refuse is shown in red and not
// applied), whether it is mirrored, a contraction slider that deforms the face live, and the
// muscle tool's settings (attachment depth, mirroring of new muscles, influence overlay).
#pragma once

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListView;
class QPushButton;
class QSlider;

namespace avatara::editor {

class AvatarDocument;
class EditorState;
class MuscleListModel;

class MusclePanel final : public QWidget {
  Q_OBJECT

 public:
  MusclePanel(EditorState* state, QWidget* parent = nullptr);
  void setDocument(AvatarDocument* document);
  MuscleListModel* model() const { return model_; }
  QSlider* contractionSlider() const { return contraction_; }

 private:
  void showSelection();
  void valueEdited();
  bool check();  // shows what is wrong with the typed values; true when nothing is
  void deleteSelected();

  AvatarDocument* document_ = nullptr;
  EditorState* state_;
  MuscleListModel* model_;
  QListView* list_;
  QLabel *title_, *ends_, *problem_;
  QDoubleSpinBox *zoneAngle_, *innerRadius_, *outerRadius_, *elasticity_, *depth_;
  QCheckBox *mirrored_, *mirrorNew_, *influence_;
  QSlider* contraction_;
  QPushButton* delete_;
  bool updating_ = false;
};

}  // namespace avatara::editor
