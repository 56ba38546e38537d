// The Transitions dock: for the unit chosen on the annotation timeline, the motion graph's
// edges leaving and entering it — the other clip and frame, the cost, the blend — cheapest
// first. Previewing one plays it on the avatar as the splicer would blend it: a second of the
// source, the blend, a second of the target carried onto the source's floor position. The graph
// is rebuilt in the background with a progress dialog (Cancel keeps the old graph).
#pragma once

#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QWidget>

#include "motiondb/database.h"
#include "runtime/model/avatar_frame.h"

class QLabel;
class QPushButton;
class QTableWidget;
class QTimer;

namespace avatara::player {
class ClipPlayer;
}

namespace avatara::editor {

class AvatarDocument;
class MotionDocument;
class Viewport;

class TransitionsPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit TransitionsPanel(Viewport* viewport, QWidget* parent = nullptr);
  ~TransitionsPanel() override;
  void setDocument(MotionDocument* document);
  void setAvatarDocument(AvatarDocument* document);

  // Lists the edges of unit `unit` of `clip` (0: none).
  void setUnit(long long clip, long long unit);
  const std::vector<motiondb::TransitionRow>& transitions() const { return rows_; }
  // Plays row `index` of the list on the avatar, looping, until stopped; false if it cannot.
  bool preview(int index);
  void stop();
  bool previewing() const;
  // The motion being previewed (on the database's skeleton), or null.
  const body::Clip* previewMotion() const { return motion_.get(); }
  // Rebuilds the graph on a worker thread; false when cancelled or refused.
  bool rebuildGraph();

  QTableWidget* table() const { return table_; }

 private:
  void refresh();
  void tick();

  Viewport* viewport_;
  MotionDocument* document_ = nullptr;
  AvatarDocument* avatar_ = nullptr;
  long long clip_ = 0, unit_ = 0;
  std::vector<motiondb::TransitionRow> rows_;
  QLabel* summary_;
  QTableWidget* table_;
  QPushButton* previewButton_;
  QPushButton* rebuild_;
  QTimer* clock_;
  QElapsedTimer elapsed_;
  std::unique_ptr<body::Clip> motion_;
  std::unique_ptr<player::ClipPlayer> player_;
  model::AvatarFrame frame_;
};

}  // namespace avatara::editor
