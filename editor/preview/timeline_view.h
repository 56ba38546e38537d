// The tracks of a performance under the preview, after SmartBody's BML viewer: words, the
// phonemes the TTS spoke, the speech's waveform, the visemes of Table 1 by name (or number where
// there is no room), expressions with their envelopes, head moves and gaze shifts, and gestures
// with their requested strokes and — once spliced from a unit database — where each stroke
// landed (more than a frame off its word is marked in red), over the performance's time; a
// playhead that follows playback, and that the user drags to scrub.
#pragma once

#include <string>
#include <vector>

#include <QWidget>

namespace avatara::pipeline {
struct Schedule;
}
namespace avatara::speech {
struct Speech;
}
namespace avatara::player {
class Life;
}
namespace avatara::motion {
struct SplicedUnit;
}

namespace avatara::editor {

class TimelineView final : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineView(QWidget* parent = nullptr);

  // The schedule shown over [begin, end] seconds (null: nothing); it must outlive the view's use.
  void setSchedule(const pipeline::Schedule* schedule, double begin, double end);
  // The speech under the words (starting at `offset` seconds of the schedule); null: none.
  void setSound(const speech::Speech* speech, double offset);
  // Where the spliced gestures' strokes landed (`lead`: the splice's clock minus the schedule's).
  void setLandedStrokes(const std::vector<motion::SplicedUnit>* units, double lead);
  // The life layer's own movements on the "Head, gaze" track (null: none): each saccade a tick,
  // a look-away a taller dark one, each accent's nod and brow raise a small triangle. Copied.
  void setLife(const player::Life* life);
  std::size_t lifeMarks() const { return saccades_.size() + accents_.size(); }
  // Where the ticks of that track are drawn, for tests: the row's bottom third.
  double lifeTickY() const;
  // Gestures whose stroke landed more than a frame (1/30 s) from where it was asked for.
  int missedStrokes() const;
  // The visemes' names from the face's knowledge base ("b p m" for 1), written where a
  // viseme's box is wide enough, its number otherwise.
  void setVisemeNames(std::vector<std::string> names) { visemeNames_ = std::move(names); update(); }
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
  // The waveform as each 5 ms's peak, 0..1.
  std::vector<float> peaks_;
  std::vector<std::string> visemeNames_;  // by id, [0] unused
  std::vector<std::pair<double, std::string>> phonemes_;  // the TTS's phoneme events: start, mnemonic
  double soundOffset_ = 0.0;
  struct Landed {
    double requested, landed;
  };
  std::vector<Landed> landed_;
  std::vector<std::pair<double, bool>> saccades_;  // start, a look-away
  std::vector<double> accents_;
  double begin_ = 0.0, end_ = 1.0, time_ = 0.0;
};

}  // namespace avatara::editor
