// The annotation timeline under the viewport, ELAN-style: tiers over the frames of one clip —
// its units, the function each is annotated with, the gesture phases between its sync points,
// and the sync points themselves as marks to drag (those the database estimated from the motion
// as dashed ghosts, until double-clicked to accept or dragged) — with a playhead to scrub. Dragging a
// unit's edge trims it (a boundary two units share moves for both); dragging a sync point
// moves it between its neighbours. The timeline only shows and proposes: what the user drags
// arrives as a signal, and the panel turns it into an edit of the database.
#pragma once

#include <optional>
#include <string>

#include <QWidget>

#include "motiondb/database.h"

namespace avatara::editor {

class AnnotationTimeline final : public QWidget {
  Q_OBJECT

 public:
  enum class Tier { Ruler, Units, Function, Phases, Sync };

  explicit AnnotationTimeline(QWidget* parent = nullptr);

  // The units of a clip of `frames` frames (null: nothing shown).
  void setUnits(const motiondb::ClipUnits* units, std::size_t frames);
  void setPlayhead(double frame);
  double playhead() const { return playhead_; }
  void selectUnit(long long unit);
  long long selectedUnit() const { return selected_; }

  // The visible frames; the wheel with Ctrl zooms about the cursor, without it scrolls.
  void setView(double first, double last);
  double viewFirst() const { return viewFirst_; }
  double viewLast() const { return viewLast_; }

  // Geometry, for the mouse and for tests alike.
  double xOf(double frame) const;
  double frameAt(double x) const;
  QRect tierRect(Tier tier) const;

  QSize sizeHint() const override { return {900, 150}; }

 signals:
  void scrubbed(double frame);
  void unitClicked(long long unit);
  void syncPointMoved(long long unit, const QString& name, double frame);
  // A ghost (a sync point the database estimated) double-clicked: accepted where it is.
  void syncPointAccepted(long long unit, const QString& name);
  // A unit's first (atEnd false) or last frame dragged to `frame`.
  void edgeMoved(long long unit, bool atEnd, std::size_t frame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  struct Drag {
    enum class Kind { None, Scrub, SyncPoint, Edge } kind = Kind::None;
    long long unit = 0;
    std::string name;      // the sync point
    bool atEnd = false;    // the edge
    double frame = 0.0;    // where it is now
    double low = 0.0, high = 0.0;  // how far it may go
  };
  const motiondb::UnitRow* unitRow(long long id) const;
  Tier tierAt(int y) const;

  const motiondb::ClipUnits* units_ = nullptr;
  std::optional<long long> shownClip_;  // whose units units_ points to
  std::size_t frames_ = 0;
  double viewFirst_ = 0.0, viewLast_ = 1.0, playhead_ = 0.0;
  long long selected_ = 0;
  Drag drag_;
};

}  // namespace avatara::editor
