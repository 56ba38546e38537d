// The preview dock: type a sentence (English, or Mandarin in characters or tone-numbered
// pinyin), open a script (tagged XML or BML) or a recording of the typed sentence, and the
// avatar performs it as the runtime will
// — visemes, expressions, head moves, gaze, gestures spliced from the unit database — with its
// sound and its tracks on a timeline under the words. The pipeline runs in the background;
// playback keeps its own clock (with no sound device it plays silently at the right speed), and
// the playhead scrubs.
#pragma once

#include <memory>

#include <QTemporaryDir>

#include <QElapsedTimer>
#include <QWidget>

#include "runtime/core/result.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::pipeline {
struct ScheduleRequest;
}

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTimer;

namespace avatara::editor {

class AvatarDocument;
class PerformancePreview;
class SpeechSound;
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
  // Schedules a script file (its language from the file; the typed text is left alone).
  void speakScript(const QString& file);
  // Performs a recording in place of the voice, lip-synced from the typed text, which must be
  // what it says (English; docs/recorded-speech.md). False, with the reason shown, when there
  // is no text to align it with.
  bool speakRecording(const QString& file);
  // The unit database gestures are spliced from (empty: none).
  void setMotionDatabase(const QString& file);
  void play();
  void pause();
  bool playing() const;
  // Shows the performance at t (seconds of the schedule; speech starts at 0).
  void seek(double t);
  // Back to the editing pose in the viewport.
  void stop();
  // Renders the performance to an mp4 with its sound, through the recorder `avatara say`
  // uses, showing progress (Cancel leaves no file): the body view when gestures are spliced,
  // the bust otherwise.
  Status renderVideo(const QString& file, int width = 720, int height = 720);

  PerformancePreview* preview() const { return preview_; }
  SpeechSound* sound() const { return sound_; }
  TimelineView* timeline() const { return timeline_; }

 private:
  void tick();
  void showAt(double t);
  void schedule(const pipeline::ScheduleRequest& request);

  Viewport* viewport_;
  AvatarDocument* document_ = nullptr;
  PerformancePreview* preview_;
  SpeechSound* sound_;
  TimelineView* timeline_;
  QLineEdit* text_;
  QComboBox* language_;
  QPushButton* speak_;
  QPushButton* script_;
  QPushButton* recording_;
  QPushButton* playPause_;
  QPushButton* gestures_;
  QTemporaryDir scratch_;  // the BML a recording is performed through
  QPushButton* render_;
  QLabel* status_;
  QTimer* clock_;
  QElapsedTimer elapsed_;
  double playFrom_ = 0.0;
  model::AvatarFrame frame_;
};

}  // namespace avatara::editor
