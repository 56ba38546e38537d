// The Annotation dock: the chosen clip on the annotation timeline, played on the avatar in the
// viewport (retargeted onto its biped as `avatara play` does), with the keys annotators know:
// Space plays and pauses, J/K/L shuttle (back, stop, forward; again for faster), ←/→ step a
// frame, S splits the unit at the playhead, M merges it with the next, B marks a boundary while
// playing (moved back by a reaction delay), A accepts the selected unit's estimated sync points
// (the timeline's ghosts), Enter annotates it with the chosen function. Every edit goes through
// the MotionDocument: one transaction, one undo step.
#pragma once

#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QWidget>

#include "runtime/model/avatar_frame.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTimer;

namespace avatara::player {
class ClipPlayer;
}

namespace avatara::editor {

class AnnotationTimeline;
class AvatarDocument;
class MotionDocument;
class Viewport;

class AnnotationPanel final : public QWidget {
  Q_OBJECT

 public:
  // Seconds an annotator's B key is pressed after the boundary they saw (ELAN's "reaction
  // time" correction; 0.2 s is the usual simple reaction time to a visual event).
  static constexpr double kReactionDelay = 0.2;

  explicit AnnotationPanel(Viewport* viewport, QWidget* parent = nullptr);
  ~AnnotationPanel() override;
  void setDocument(MotionDocument* document);
  void setAvatarDocument(AvatarDocument* document);

  void setClip(long long clip);
  long long clip() const { return clip_; }
  void selectUnit(long long unit);
  long long selectedUnit() const;

  // Transport. Speeds are clip seconds per second: 1 plays, -2 shuttles back twice as fast.
  void play(double speed = 1.0);
  void pause();
  bool playing() const;
  double speed() const { return speed_; }
  void seek(double frame);
  double playhead() const;
  void setLoop(bool on);

  // The edits, at the playhead or on the selected unit; false when refused.
  bool splitAtPlayhead();
  bool markBoundary();  // B: a split at the playhead less the reaction delay
  bool mergeWithNext();
  bool annotateSelected(const QString& function);
  bool removeAnnotation();
  bool moveSyncPoint(long long unit, const QString& name, double frame);
  // Accepts an estimated sync point (all of the selected unit's with an empty name: key A).
  bool acceptSyncPoint(long long unit, const QString& name);
  bool moveEdge(long long unit, bool atEnd, std::size_t frame);

  AnnotationTimeline* timeline() const { return timeline_; }
  QComboBox* functionBox() const { return function_; }

 signals:
  void unitSelected(long long unit);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool handleKey(int key);
  void tick();
  void showAt(double frame);
  void refreshUnits();
  void rebuildPlayer();
  void updateLabel();
  // The unit under the playhead (the later at a shared boundary), or 0.
  long long unitAtPlayhead() const;
  std::pair<double, double> loopRange() const;

  Viewport* viewport_;
  MotionDocument* document_ = nullptr;
  AvatarDocument* avatar_ = nullptr;
  long long clip_ = 0;
  AnnotationTimeline* timeline_;
  QPushButton* playPause_;
  QCheckBox* loop_;
  QCheckBox* unitOnly_;
  QLabel* position_;
  QComboBox* function_;
  QLineEdit* annotator_;
  QLineEdit* comment_;
  QTimer* clock_;
  QElapsedTimer elapsed_;
  double playFrom_ = 0.0, speed_ = 0.0;
  std::unique_ptr<player::ClipPlayer> player_;
  model::AvatarFrame frame_;
};

}  // namespace avatara::editor
