#include "editor/annotation/annotation_timeline.h"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "runtime/body/keyframe_clip.h"

namespace avatara::editor {

namespace {

constexpr int kLabelWidth = 90;
constexpr int kRulerHeight = 18;
constexpr int kTierHeight = 24;
constexpr int kGrab = 5;  // pixels within which an edge or a mark is caught

struct PhaseLook {
  const char* from;
  const char* to;
  const char* name;
  QColor colour;
};
const PhaseLook kPhaseLooks[] = {
    {"start", "ready", "prep", QColor(120, 170, 230)},         {"ready", "strokeStart", "hold", QColor(170, 170, 170)},
    {"strokeStart", "strokeEnd", "stroke", QColor(240, 150, 40)}, {"strokeEnd", "relax", "hold", QColor(170, 170, 170)},
    {"relax", "end", "retract", QColor(130, 200, 130)},
};

const char* const kTierNames[] = {"", "Units", "Function", "Phases", "Sync"};

// The sync points' order, for how far a dragged one may go.
int orderOf(const std::string& name) {
  for (int i = 0; i < int(std::size(body::kSyncPoints)); ++i)
    if (name == body::kSyncPoints[i]) return i;
  return -1;
}

}  // namespace

AnnotationTimeline::AnnotationTimeline(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(kRulerHeight + 4 * kTierHeight + 6);
  setFocusPolicy(Qt::StrongFocus);
}

void AnnotationTimeline::setUnits(const motiondb::ClipUnits* units, std::size_t frames) {
  // The clip shown is remembered by id: the units shown before may be gone already (a document
  // reload replaces them all before it says so).
  const std::optional<long long> clip = units ? std::optional(units->clip) : std::nullopt;
  const bool otherClip = !clip || clip != shownClip_ || frames != frames_;
  shownClip_ = clip;
  units_ = units;
  frames_ = frames;
  drag_ = {};
  if (otherClip) {
    viewFirst_ = 0.0;
    viewLast_ = std::max<double>(1.0, double(frames) - 1.0);
    playhead_ = 0.0;
  }
  if (selected_ && !unitRow(selected_)) selected_ = 0;
  update();
}

void AnnotationTimeline::setPlayhead(double frame) {
  playhead_ = std::clamp(frame, 0.0, std::max(0.0, double(frames_) - 1.0));
  // Keep the playhead in view while playing.
  if (playhead_ < viewFirst_ || playhead_ > viewLast_) {
    const double span = viewLast_ - viewFirst_;
    setView(playhead_ - span * 0.1, playhead_ + span * 0.9);
  }
  update();
}

void AnnotationTimeline::selectUnit(long long unit) {
  selected_ = unit;
  update();
}

void AnnotationTimeline::setView(double first, double last) {
  const double end = std::max(1.0, double(frames_) - 1.0);
  const double span = std::clamp(last - first, 4.0, end);
  first = std::clamp(first, 0.0, end - span);
  viewFirst_ = first;
  viewLast_ = first + span;
  update();
}

double AnnotationTimeline::xOf(double frame) const {
  return kLabelWidth + (frame - viewFirst_) / (viewLast_ - viewFirst_) * std::max(1, width() - kLabelWidth - 6);
}

double AnnotationTimeline::frameAt(double x) const {
  return viewFirst_ + (x - kLabelWidth) / std::max(1, width() - kLabelWidth - 6) * (viewLast_ - viewFirst_);
}

QRect AnnotationTimeline::tierRect(Tier tier) const {
  if (tier == Tier::Ruler) return {kLabelWidth, 0, width() - kLabelWidth, kRulerHeight};
  const int row = int(tier) - 1;
  return {kLabelWidth, kRulerHeight + 2 + row * kTierHeight, width() - kLabelWidth, kTierHeight - 2};
}

AnnotationTimeline::Tier AnnotationTimeline::tierAt(int y) const {
  for (Tier t : {Tier::Ruler, Tier::Units, Tier::Function, Tier::Phases, Tier::Sync})
    if (y >= tierRect(t).top() && y <= tierRect(t).bottom() + 2) return t;
  return Tier::Ruler;
}

const motiondb::UnitRow* AnnotationTimeline::unitRow(long long id) const {
  if (!units_) return nullptr;
  auto it = std::find_if(units_->units.begin(), units_->units.end(), [&](const auto& u) { return u.id == id; });
  return it == units_->units.end() ? nullptr : &*it;
}

void AnnotationTimeline::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  p.setRenderHint(QPainter::Antialiasing, false);
  QFont small = font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.85));
  p.setFont(small);
  // Tier names and their bands.
  for (Tier t : {Tier::Units, Tier::Function, Tier::Phases, Tier::Sync}) {
    const QRect r = tierRect(t);
    p.fillRect(QRect(r.left(), r.top(), r.width(), r.height()), palette().alternateBase());
    p.setPen(palette().text().color());
    p.drawText(QRect(4, r.top(), kLabelWidth - 8, r.height()), Qt::AlignVCenter | Qt::AlignLeft, tr(kTierNames[int(t)]));
  }
  if (!units_ || frames_ == 0) {
    p.drawText(rect().adjusted(kLabelWidth, kRulerHeight, 0, 0), Qt::AlignCenter, tr("Choose a clip in the Clips dock"));
    return;
  }
  p.setClipRect(QRect(kLabelWidth, 0, width() - kLabelWidth, height()));
  const double fps = 30.0;  // labels only; frames are the timeline's unit
  // Ruler: a tick every frame when there is room, labelled in frames.
  const QRect ruler = tierRect(Tier::Ruler);
  const double pxPerFrame = xOf(1.0) - xOf(0.0);
  const int step = pxPerFrame > 8 ? 1 : pxPerFrame > 1.6 ? 5 : pxPerFrame > 0.35 ? 30 : 150;
  p.setPen(palette().mid().color());
  for (int f = int(std::ceil(viewFirst_ / step)) * step; f <= viewLast_; f += step) {
    const int x = int(xOf(f));
    const bool major = f % (step * (step == 1 ? 5 : 6)) == 0;
    p.drawLine(x, ruler.bottom() - (major ? 8 : 4), x, ruler.bottom());
    if (major) p.drawText(x + 2, ruler.top() + 10, QString::number(f));
  }
  (void)fps;

  const QColor unitColour(90, 120, 170), selectedColour(60, 150, 230);
  for (const auto& u : units_->units) {
    double first = double(u.first), last = double(u.last);
    if (drag_.kind == Drag::Kind::Edge && drag_.unit == u.id) (drag_.atEnd ? last : first) = drag_.frame;
    const int x0 = int(xOf(first)), x1 = int(xOf(last));
    const QRect unitBox(x0, tierRect(Tier::Units).top(), std::max(1, x1 - x0), tierRect(Tier::Units).height());
    p.fillRect(unitBox.adjusted(1, 1, -1, -1), u.id == selected_ ? selectedColour : unitColour);
    p.setPen(Qt::white);
    p.drawText(unitBox.adjusted(3, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, QString::number(u.id));
    if (!u.annotations.empty()) {
      const QRect f(x0, tierRect(Tier::Function).top(), std::max(1, x1 - x0), tierRect(Tier::Function).height());
      p.fillRect(f.adjusted(1, 1, -1, -1), QColor(230, 215, 150));
      p.setPen(Qt::black);
      QString text = QString::fromStdString(u.annotations.front().function);
      if (u.annotations.size() > 1) text += QStringLiteral(" +%1").arg(u.annotations.size() - 1);
      p.drawText(f.adjusted(3, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, text);
    }
    // Where each sync point is shown: dragged, or stored.
    std::map<std::string, double> marks;
    for (const auto& [name, frame] : u.phases) marks[name] = frame;
    if (drag_.kind == Drag::Kind::SyncPoint && drag_.unit == u.id) marks[drag_.name] = drag_.frame;
    const QRect phases = tierRect(Tier::Phases);
    for (const PhaseLook& look : kPhaseLooks) {
      auto a = marks.find(look.from), b = marks.find(look.to);
      if (a == marks.end() || b == marks.end() || b->second <= a->second) continue;
      const QRect r(int(xOf(a->second)), phases.top(), std::max(1, int(xOf(b->second)) - int(xOf(a->second))), phases.height());
      p.fillRect(r.adjusted(0, 3, 0, -3), look.colour);
      p.setPen(Qt::black);
      if (r.width() > 30) p.drawText(r, Qt::AlignCenter, tr(look.name));
    }
    const QRect sync = tierRect(Tier::Sync);
    p.setRenderHint(QPainter::Antialiasing, true);
    for (const auto& [name, frame] : marks) {
      const double x = xOf(frame);
      const double y = sync.center().y();
      const bool stroke = name == "stroke";
      const double r = stroke ? 6.0 : 4.5;
      QPolygonF diamond({QPointF(x, y - r), QPointF(x + r, y), QPointF(x, y + r), QPointF(x - r, y)});
      // A point the database estimated is a ghost — dashed, unfilled — until accepted or moved.
      const bool ghost = u.estimated.count(name) && !(drag_.kind == Drag::Kind::SyncPoint && drag_.unit == u.id && drag_.name == name);
      if (ghost) {
        p.setPen(QPen(QColor(110, 110, 110), 1, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
      } else {
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(stroke ? QColor(240, 110, 20) : QColor(250, 250, 250));
      }
      p.drawPolygon(diamond);
    }
    p.setRenderHint(QPainter::Antialiasing, false);
  }
  // The playhead, over every tier.
  const int x = int(std::lround(xOf(playhead_)));
  p.setPen(QPen(QColor(220, 40, 40), 2));
  p.drawLine(x, 0, x, height());
}

void AnnotationTimeline::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !units_) return;
  const QPointF at = event->position();
  if (at.x() < kLabelWidth) return;
  const Tier tier = tierAt(int(at.y()));
  drag_ = {};
  if (tier == Tier::Sync) {
    // The nearest sync point within reach.
    double best = kGrab + 1;
    for (const auto& u : units_->units) {
      for (const auto& [name, frame] : u.phases) {
        const double d = std::abs(xOf(frame) - at.x());
        if (d >= best) continue;
        best = d;
        drag_.kind = Drag::Kind::SyncPoint;
        drag_.unit = u.id;
        drag_.name = name;
        drag_.frame = frame;
        // Between its neighbours in BML order, inside its unit.
        drag_.low = double(u.first);
        drag_.high = double(u.last);
        for (const auto& [other, f] : u.phases) {
          if (orderOf(other) < orderOf(name)) drag_.low = std::max(drag_.low, double(f));
          if (orderOf(other) > orderOf(name)) drag_.high = std::min(drag_.high, double(f));
        }
      }
    }
  } else if (tier == Tier::Units) {
    double best = kGrab + 1;
    for (std::size_t i = 0; i < units_->units.size(); ++i) {
      const auto& u = units_->units[i];
      for (bool atEnd : {false, true}) {
        const double frame = double(atEnd ? u.last : u.first);
        const double d = std::abs(xOf(frame) - at.x());
        // A shared boundary is caught by the unit on the side of the cursor.
        if (d > best || (d == best && (at.x() < xOf(frame)) != atEnd)) continue;
        best = d;
        drag_.kind = Drag::Kind::Edge;
        drag_.unit = u.id;
        drag_.atEnd = atEnd;
        drag_.frame = frame;
        drag_.low = atEnd ? double(u.first + 1) : (i > 0 ? double(units_->units[i - 1].first + 1) : 0.0);
        drag_.high = atEnd ? (i + 1 < units_->units.size() ? double(units_->units[i + 1].last - 1) : double(frames_ - 1))
                           : double(u.last - 1);
      }
    }
    if (drag_.kind == Drag::Kind::None) {
      for (const auto& u : units_->units) {
        if (at.x() >= xOf(double(u.first)) && at.x() <= xOf(double(u.last))) {
          selected_ = u.id;
          emit unitClicked(u.id);
        }
      }
      update();
      return;
    }
  }
  if (drag_.kind == Drag::Kind::None) {
    drag_.kind = Drag::Kind::Scrub;
    setPlayhead(std::round(frameAt(at.x())));
    emit scrubbed(playhead_);
  }
  update();
}

void AnnotationTimeline::mouseMoveEvent(QMouseEvent* event) {
  const double frame = frameAt(event->position().x());
  switch (drag_.kind) {
    case Drag::Kind::None:
      return;
    case Drag::Kind::Scrub:
      setPlayhead(std::round(frame));
      emit scrubbed(playhead_);
      return;
    case Drag::Kind::SyncPoint:
      drag_.frame = std::clamp(frame, drag_.low, drag_.high);
      break;
    case Drag::Kind::Edge:
      drag_.frame = std::clamp(std::round(frame), drag_.low, drag_.high);
      break;
  }
  update();
}

void AnnotationTimeline::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const Drag done = std::exchange(drag_, Drag{});
  update();
  if (done.kind == Drag::Kind::SyncPoint) {
    const motiondb::UnitRow* u = unitRow(done.unit);
    if (u && std::abs(u->phases.at(done.name) - done.frame) > 1e-3) emit syncPointMoved(done.unit, QString::fromStdString(done.name), done.frame);
  } else if (done.kind == Drag::Kind::Edge) {
    const motiondb::UnitRow* u = unitRow(done.unit);
    if (u && std::size_t(done.frame) != (done.atEnd ? u->last : u->first)) emit edgeMoved(done.unit, done.atEnd, std::size_t(done.frame));
  }
}

void AnnotationTimeline::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !units_ || tierAt(int(event->position().y())) != Tier::Sync) return;
  drag_ = {};
  // A double-click on a ghost accepts the estimate where it is.
  for (const auto& u : units_->units)
    for (const auto& name : u.estimated)
      if (auto it = u.phases.find(name); it != u.phases.end() && std::abs(xOf(it->second) - event->position().x()) <= kGrab) {
        emit syncPointAccepted(u.id, QString::fromStdString(name));
        return;
      }
}

void AnnotationTimeline::wheelEvent(QWheelEvent* event) {
  if (!units_) return;
  const double steps = event->angleDelta().y() / 120.0;
  const double span = viewLast_ - viewFirst_;
  if (event->modifiers() & Qt::ControlModifier) {
    const double about = frameAt(event->position().x());
    const double scale = std::pow(0.8, steps);
    setView(about - (about - viewFirst_) * scale, about + (viewLast_ - about) * scale);
  } else {
    setView(viewFirst_ - steps * span * 0.1, viewLast_ - steps * span * 0.1);
  }
  event->accept();
}

}  // namespace avatara::editor
