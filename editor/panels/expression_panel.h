// The face dock: see any expression or any of the paper's 20 visemes on the face at an
// intensity; with an expression shown, its action-unit sliders edit it (undoably, saved with
// the layout), and new expressions are made from the sliders; with a viseme shown, both its
// action units and its own channels (muscles, the jaw) are edited, and saved into the visemes
// file; with neither, the sliders — one per action unit and one per muscle — compose a pose to
// look at. Contact sheets of every expression or viseme are drawn by the same code as
// `avatara face --sheet`.
#pragma once

#include <string>
#include <vector>

#include <QWidget>

class QComboBox;
class QLabel;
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

  // The expression the action-unit sliders edit, or empty when they compose a free pose.
  std::string editedExpression() const;
  // The viseme the sliders edit (1..20), or 0.
  int editedViseme() const;

 private:
  void reloadList();
  void reloadUnits();
  void reloadChannels();
  void applyShown();
  void showUnits();
  void unitMoved(int id, int value);
  void channelMoved(const std::string& channel, float value);
  void addExpression();
  void deleteExpression();
  void contactSheet(bool visemes);

  AvatarDocument* document_ = nullptr;
  EditorState* state_;
  QComboBox* shown_;
  QSlider* intensity_;
  QVBoxLayout* units_;
  std::vector<std::pair<int, QSlider*>> unitSliders_;  // AU id, slider
  std::vector<QSlider*> channelSliders_;
  QLabel* channelsTitle_;
  std::vector<std::string> channelNames_;
  QVBoxLayout* channels_;
  int gesture_ = 0;
  bool updating_ = false;
};

}  // namespace avatara::editor
