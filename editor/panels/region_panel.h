// The regions dock: the layout's regions, the one the brush paints into, the brush's settings,
// a new painted region, and normalising a painted layer (its strongest weight becomes 1).
#pragma once

#include <QWidget>

class QListWidget;

namespace avatara::editor {

class AvatarDocument;
class EditorState;

class RegionPanel final : public QWidget {
  Q_OBJECT

 public:
  RegionPanel(EditorState* state, QWidget* parent = nullptr);
  void setDocument(AvatarDocument* document);

 private:
  void reload();
  void newRegion();
  void normalise();

  AvatarDocument* document_ = nullptr;
  EditorState* state_;
  QListWidget* list_;
};

}  // namespace avatara::editor
