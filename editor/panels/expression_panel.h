// The face dock: see any expression or any of the paper's 20 visemes on the face at an
// intensity, or compose a pose from action-unit sliders; and a contact sheet of every
// expression or viseme, drawn by the same code as `avatara face --sheet`.
#pragma once

#include <vector>

#include <QWidget>

class QComboBox;
class QSlider;
class QVBoxLayout;

namespace avatara::editor {

class AvatarDocument;
class EditorState;

class ExpressionPanel final : public QWidget {
  Q_OBJECT

 public:
  ExpressionPanel(EditorState* state, QWidget* parent = nullptr);
  void setDocument(AvatarDocument* document);

 private:
  void reload();
  void applyShown();
  void contactSheet(bool visemes);

  AvatarDocument* document_ = nullptr;
  EditorState* state_;
  QComboBox* shown_;
  QSlider* intensity_;
  QVBoxLayout* units_;
  std::vector<QSlider*> unitSliders_;
};

}  // namespace avatara::editor
