// The rotators dock: the jaw, the eyelids and the sphincter. For a rotator its pivot and angle
// limits, and a slider that turns it within them; for the sphincter its centre, semi-axes,
// elasticity and push, and its contraction. Values the runtime refuses are shown, not applied.
#pragma once

#include <vector>

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QSlider;

namespace avatara::editor {

class AvatarDocument;
class EditorState;

class RotatorPanel final : public QWidget {
  Q_OBJECT

 public:
  RotatorPanel(EditorState* state, QWidget* parent = nullptr);
  void setDocument(AvatarDocument* document);

 private:
  void reload();
  void showSelection();
  void edited();
  void previewed(int value);

  AvatarDocument* document_ = nullptr;
  EditorState* state_;
  QListWidget* list_;
  QLabel *title_, *problem_;
  QDoubleSpinBox *x_, *y_, *z_, *first_, *second_, *elasticity_, *push_;
  QLabel *firstLabel_, *secondLabel_;
  QSlider* preview_;
  bool updating_ = false;
};

}  // namespace avatara::editor
