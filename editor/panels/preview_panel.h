// The preview dock: type a sentence (English, or Mandarin in characters or tone-numbered
// pinyin), press Speak, and the avatar performs it as the runtime will — visemes, expressions,
// head moves, gaze — with its tracks on a timeline under the words. The pipeline runs in the
// background; playback keeps its own clock (no sound device is needed; the sound itself is not
// played yet), and the playhead scrubs.
#pragma once

#include <memory>

#include <QElapsedTimer>
#include <QWidget>

#include "runtime/model/avatar_frame.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTimer;

namespace avatara::editor {

class AvatarDocument;
class PerformancePreview;
class TimelineView;
class Viewport;

class PreviewPanel final : public QWidget {
  Q_OBJECT

 public:
  PreviewPanel(Viewport* viewport, QWidget* parent = nullptr);
  ~PreviewPanel() override;
  void setDocument(AvatarDocument* document);

  // Schedules the typed sentence; `finished` or `failed` of the preview follow.
  void speak();
  // The unit database gestures are spliced from (empty: none).
  void setMotionDatabase(const QString& file);
  void play();
  void pause();
  bool playing() const;
  // Shows the performance at t (seconds of the schedule; speech starts at 0).
  void seek(double t);
  // Back to the editing pose in the viewport.
  void stop();

  PerformancePreview* preview() const { return preview_; }
  TimelineView* timeline() const { return timeline_; }

 private:
  void tick();
  void showAt(double t);

  Viewport* viewport_;
  AvatarDocument* document_ = nullptr;
  PerformancePreview* preview_;
  TimelineView* timeline_;
  QLineEdit* text_;
  QComboBox* language_;
  QPushButton* speak_;
  QPushButton* playPause_;
  QPushButton* gestures_;
  QLabel* status_;
  QTimer* clock_;
  QElapsedTimer elapsed_;
  double playFrom_ = 0.0;
  model::AvatarFrame frame_;
};

}  // namespace avatara::editor
