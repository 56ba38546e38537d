// The tracks of a performance under the preview, after SmartBody's BML viewer: words, the
// visemes of Table 1 by number, expressions with their envelopes, head moves and gestures with
// their strokes, over the performance's time; a playhead that follows playback, and that the
// user drags (or clicks) to scrub.
#pragma once

#include <QWidget>

namespace avatara::pipeline {
struct Schedule;
}

namespace avatara::editor {

class TimelineView final : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineView(QWidget* parent = nullptr);

  // The schedule shown over [begin, end] seconds (null: nothing); it must outlive the view's use.
  void setSchedule(const pipeline::Schedule* schedule, double begin, double end);
  void setTime(double t);
  double time() const { return time_; }
  // Where a time is drawn, and the time under an x: for tests and the mouse alike.
  double xOf(double t) const;
  double timeAt(double x) const;

  QSize sizeHint() const override { return {800, 150}; }

 signals:
  void scrubbed(double t);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  const pipeline::Schedule* schedule_ = nullptr;
  double begin_ = 0.0, end_ = 1.0, time_ = 0.0;
};

}  // namespace avatara::editor
