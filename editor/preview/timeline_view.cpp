#include "editor/preview/timeline_view.h"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>

#include "runtime/motion/splicer.h"
#include "runtime/player/life.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::editor {

namespace {

constexpr int kLabelWidth = 90;  // the tracks' names on the left
constexpr int kRuler = 16;       // seconds along the top
constexpr int kTrackCount = 7;
constexpr double kPeakSeconds = 0.005;
constexpr double kFrame = 1.0 / 30.0;  // a stroke further off its word than this is a miss

const char* const kTracks[] = {"Words", "Phonemes", "Sound", "Visemes", "Expressions", "Head, gaze", "Gestures"};

}  // namespace

TimelineView::TimelineView(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(kRuler + kTrackCount * 15 + 4);
  setMouseTracking(false);
}

void TimelineView::setSchedule(const pipeline::Schedule* schedule, double begin, double end) {
  schedule_ = schedule;
  begin_ = begin;
  end_ = std::max(end, begin + 1e-3);
  time_ = std::clamp(time_, begin_, end_);
  update();
}

void TimelineView::setSound(const speech::Speech* speech, double offset) {
  peaks_.clear();
  phonemes_.clear();
  soundOffset_ = offset;
  if (speech && speech->sampleRate > 0)
    for (const speech::SpeechEvent& e : speech->events)
      if (e.kind == speech::SpeechEventKind::Phoneme) phonemes_.emplace_back(double(e.sample) / speech->sampleRate, e.name);
  if (speech && speech->sampleRate > 0) {
    const std::size_t bin = std::max<std::size_t>(1, std::size_t(kPeakSeconds * speech->sampleRate));
    for (std::size_t i = 0; i < speech->samples.size(); i += bin) {
      int peak = 0;
      for (std::size_t j = i; j < std::min(speech->samples.size(), i + bin); ++j) peak = std::max(peak, std::abs(int(speech->samples[j])));
      peaks_.push_back(float(peak) / 32768.0f);
    }
  }
  update();
}

void TimelineView::setLife(const player::Life* life) {
  saccades_.clear();
  accents_.clear();
  if (life) {
    for (const player::Saccade& s : life->saccades()) saccades_.emplace_back(s.start, s.lookAway);
    for (const player::Accent& a : life->accents()) accents_.push_back(a.time);
  }
  update();
}

double TimelineView::lifeTickY() const {
  const int row = std::max(12, (height() - kRuler - 4) / kTrackCount);  // as paintEvent lays the rows out
  return kRuler + 6 * row - 1 - 0.2 * row;
}

void TimelineView::setLandedStrokes(const std::vector<motion::SplicedUnit>* units, double lead) {
  landed_.clear();
  if (units)
    for (const motion::SplicedUnit& u : *units) landed_.push_back({u.requested - lead, u.stroke - lead});
  update();
}

int TimelineView::missedStrokes() const {
  return int(std::count_if(landed_.begin(), landed_.end(), [](const Landed& l) { return std::abs(l.landed - l.requested) > kFrame; }));
}

void TimelineView::setTime(double t) {
  time_ = std::clamp(t, begin_, end_);
  update();
}

double TimelineView::xOf(double t) const {
  return kLabelWidth + (t - begin_) / (end_ - begin_) * std::max(1, width() - kLabelWidth - 4);
}

double TimelineView::timeAt(double x) const {
  return std::clamp(begin_ + (x - kLabelWidth) / std::max(1, width() - kLabelWidth - 4) * (end_ - begin_), begin_, end_);
}

void TimelineView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !schedule_) return;
  setTime(timeAt(event->position().x()));
  emit scrubbed(time_);
}

void TimelineView::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton) || !schedule_) return;
  setTime(timeAt(event->position().x()));
  emit scrubbed(time_);
}

void TimelineView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const int kRow = std::max(12, (height() - kRuler - 4) / kTrackCount);
  painter.fillRect(rect(), palette().base());
  painter.setPen(palette().text().color());
  for (int i = 0; i < kTrackCount; ++i)
    painter.drawText(QRect(4, kRuler + i * kRow, kLabelWidth - 8, kRow), Qt::AlignVCenter | Qt::AlignLeft, tr(kTracks[i]));
  if (!schedule_) {
    painter.drawText(rect().adjusted(kLabelWidth, 0, 0, 0), Qt::AlignCenter, tr("Type a sentence and press Speak"));
    return;
  }
  // The ruler: a tick every second (every tenth when zoomed in far enough to read them).
  painter.setPen(palette().mid().color());
  const double step = (end_ - begin_) > 12.0 ? 1.0 : 0.5;
  for (double t = std::ceil(begin_ / step) * step; t <= end_; t += step) {
    const double x = xOf(t);
    painter.drawLine(QPointF(x, kRuler - 5), QPointF(x, kRuler));
    if (std::fmod(std::abs(t), 1.0) < 1e-6) painter.drawText(QPointF(x + 2, kRuler - 6), QString::number(t, 'f', 0) + QStringLiteral(" s"));
  }
  auto span = [&](int row, double a, double b, const QColor& fill, const QString& text) {
    const QRectF box(xOf(a), kRuler + row * kRow + 2, std::max(1.0, xOf(b) - xOf(a)), kRow - 4);
    painter.fillRect(box, fill);
    painter.setPen(QColor(20, 20, 20));
    if (box.width() > 12) painter.drawText(box.adjusted(2, 0, -1, 0), Qt::AlignVCenter | Qt::AlignLeft, text);
  };
  for (const pipeline::ScheduledWord& w : schedule_->words)
    span(0, w.start, w.end, QColor(170, 200, 255), QString::fromStdString(w.text));
  for (std::size_t i = 0; i < phonemes_.size(); ++i) {
    const double end = i + 1 < phonemes_.size() ? std::min(phonemes_[i + 1].first, phonemes_[i].first + 0.4) : phonemes_[i].first + 0.1;
    span(1, phonemes_[i].first + soundOffset_, end + soundOffset_, QColor(225, 225, 235), QString::fromStdString(phonemes_[i].second));
  }
  if (!peaks_.empty()) {
    // The waveform, mirrored about the track's middle.
    const double middle = kRuler + 2.5 * kRow, half = kRow / 2.0 - 2.0;
    painter.setPen(QColor(70, 110, 170));
    const int left = int(std::max<double>(kLabelWidth, xOf(soundOffset_)));
    for (int x = left; x < width() - 4; ++x) {
      const double a = timeAt(x) - soundOffset_, b = timeAt(x + 1) - soundOffset_;
      const std::size_t i0 = std::size_t(std::max(0.0, a / kPeakSeconds)), i1 = std::size_t(std::max(0.0, b / kPeakSeconds));
      if (i0 >= peaks_.size()) break;
      float peak = 0.0f;
      for (std::size_t i = i0; i <= std::min(i1, peaks_.size() - 1); ++i) peak = std::max(peak, peaks_[i]);
      const double h = std::max(0.5, double(peak) * half);
      painter.drawLine(QPointF(x, middle - h), QPointF(x, middle + h));
    }
  }
  for (const speech::VisemeSegment& v : schedule_->visemes) {
    QString label = QString::number(v.viseme);
    if (v.viseme > 0 && std::size_t(v.viseme) < visemeNames_.size() && !visemeNames_[std::size_t(v.viseme)].empty()) {
      const QString name = QString::fromStdString(visemeNames_[std::size_t(v.viseme)]);
      if (painter.fontMetrics().horizontalAdvance(name) + 4 < xOf(v.end) - xOf(v.start)) label = name;
    }
    span(3, v.start, v.end, v.viseme == 1 ? QColor(255, 170, 150) : QColor(200, 230, 190), label);
  }
  for (const pipeline::ScheduledExpression& e : schedule_->expressions) {
    // The envelope: rising to its peak, holding, falling away.
    const double top = kRuler + 4 * kRow + 3, bottom = kRuler + 5 * kRow - 3;
    const double peak = bottom - (bottom - top) * std::clamp(double(e.intensity), 0.0, 1.0);
    QPolygonF envelope{{xOf(e.approach), bottom}, {xOf(e.peak), peak}, {xOf(e.relax), peak}, {xOf(e.end), bottom}};
    painter.setBrush(QColor(255, 220, 120, 160));
    painter.setPen(QColor(160, 120, 20));
    painter.drawPolygon(envelope);
    painter.drawText(QPointF(xOf(e.peak) + 2, top + 10), QString::fromStdString(e.name));
  }
  auto movements = [&](int row, const std::vector<pipeline::ScheduledMovement>& list, const QColor& fill) {
    for (const pipeline::ScheduledMovement& m : list) {
      span(row, m.start, m.end, fill, QString::fromStdString(m.kind));
      painter.setPen(QPen(QColor(200, 40, 40), 2.0));
      const double x = xOf(m.stroke);
      painter.drawLine(QPointF(x, kRuler + row * kRow + 1), QPointF(x, kRuler + (row + 1) * kRow - 1));  // the stroke
    }
  };
  movements(5, schedule_->head, QColor(210, 190, 240));
  movements(5, schedule_->gaze, QColor(190, 225, 240));
  movements(6, schedule_->gestures, QColor(240, 200, 170));
  // The life layer under the script's own moves: saccades as ticks rising from the bottom of
  // the head-and-gaze row (look-aways taller and darker), accents as triangles at its top.
  for (const auto& [start, lookAway] : saccades_) {
    const double x = xOf(start), bottom = kRuler + 6 * kRow - 1;
    painter.setPen(QPen(lookAway ? QColor(20, 60, 140) : QColor(90, 130, 190), 1.0));
    painter.drawLine(QPointF(x, bottom), QPointF(x, bottom - (lookAway ? 0.6 : 0.35) * kRow));
  }
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (double t : accents_) {
    const double x = xOf(t), top = kRuler + 5 * kRow + 1, r = std::min(4.0, kRow / 3.0);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(140, 70, 170));
    painter.drawPolygon(QPolygonF({QPointF(x - r, top), QPointF(x + r, top), QPointF(x, top + 1.5 * r)}));
  }
  painter.setRenderHint(QPainter::Antialiasing, false);
  // Where the spliced strokes landed: a black diamond on the requested red mark when on time;
  // off by more than a frame, the diamond is red and the miss is written beside it.
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (const Landed& l : landed_) {
    const double x = xOf(l.landed), y = kRuler + 6.5 * kRow, r = std::min(5.0, kRow / 2.0 - 1.0);
    const bool missed = std::abs(l.landed - l.requested) > kFrame;
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(missed ? QColor(230, 30, 30) : QColor(30, 30, 30));
    painter.drawPolygon(QPolygonF({QPointF(x, y - r), QPointF(x + r, y), QPointF(x, y + r), QPointF(x - r, y)}));
    if (missed) {
      painter.setPen(QColor(200, 20, 20));
      painter.drawText(QPointF(x + r + 2, y + 4), tr("%1 ms off").arg(std::lround((l.landed - l.requested) * 1000.0)));
    }
  }
  painter.setRenderHint(QPainter::Antialiasing, false);
  // The playhead.
  painter.setPen(QPen(QColor(230, 60, 60), 1.5));
  const double x = xOf(time_);
  painter.drawLine(QPointF(x, 0), QPointF(x, height()));
}

}  // namespace avatara::editor
