#include "editor/tools/pivot_tool.h"

#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QUndoStack>

#include "editor/commands/edit_rotator_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/viewport/viewport.h"
#include "runtime/face/rotator.h"

namespace avatara::editor {

namespace {

constexpr float kArcRadius = 0.03f;  // metres: the arc drawn about a pivot

}  // namespace

PivotTool::PivotTool()
    : Tool(QStringLiteral("pivot"), QStringLiteral("Pivot"), QKeySequence(Qt::Key_P),
           QStringLiteral("Click a jaw or eyelid pivot to select it; drag to move it; its limits are in the Rotators panel")) {}

bool PivotTool::mousePressed(ToolContext& context, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  std::string nearest;
  double best = 10.0;
  for (const face::RotatorSpec& spec : context.document->face().layout.rotators) {
    const auto p = context.viewport->project(spec.rotator.pivot);
    if (!p) continue;
    const double d = std::hypot(p->x() - event->position().x(), p->y() - event->position().y());
    if (d <= best) best = d, nearest = spec.rotator.name;
  }
  if (nearest.empty()) return false;
  context.state->selectRotator(nearest);
  dragging_ = nearest;
  static int drags = 0;
  gesture_ = ++drags;
  return true;
}

bool PivotTool::mouseMoved(ToolContext& context, QMouseEvent* event) {
  if (dragging_.empty()) return false;
  AvatarDocument& document = *context.document;
  const auto owner = document.rotatorOwner(dragging_);
  const face::RotatorSpec* drawn = nullptr;
  for (const face::RotatorSpec& spec : document.face().layout.rotators)
    if (spec.rotator.name == dragging_) drawn = &spec;
  if (!owner || !drawn) return true;
  const glm::vec3 at = context.viewport->onViewPlane(event->position(), drawn->rotator.pivot);
  face::RotatorSpec after = *document.findRotator(owner->name);
  after.rotator.pivot = owner->mirrored ? face::mirrorPoint(at, document.layout().symmetryX) : at;
  document.undoStack()->push(new EditRotatorCommand(&document, *document.findRotator(owner->name), after, gesture_));
  return true;
}

bool PivotTool::mouseReleased(ToolContext&, QMouseEvent*) {
  dragging_.clear();
  return true;
}

void PivotTool::paint(ToolContext& context, QPainter& painter) {
  painter.setRenderHint(QPainter::Antialiasing);
  for (const face::RotatorSpec& spec : context.document->face().layout.rotators) {
    const face::Rotator& r = spec.rotator;
    const auto p = context.viewport->project(r.pivot);
    if (!p) continue;
    const bool selected = r.name == context.state->selectedRotator();
    painter.setPen(QPen(selected ? QColor(255, 210, 60) : QColor(120, 220, 255), selected ? 2.0 : 1.2));
    painter.drawLine(*p - QPointF(7, 0), *p + QPointF(7, 0));
    painter.drawLine(*p - QPointF(0, 7), *p + QPointF(0, 7));
    painter.drawText(*p + QPointF(8, -6), QString::fromStdString(r.name));
    if (!selected) continue;
    // The turn of a point in front of the pivot, from the smallest angle to the largest.
    const glm::vec3 front = r.pivot + glm::vec3(0.0f, 0.0f, kArcRadius);
    QPainterPath arc;
    for (int i = 0; i <= 32; ++i) {
      const float angle = r.minAngle + (r.maxAngle - r.minAngle) * float(i) / 32.0f;
      const auto q = context.viewport->project(face::rotateAboutX(front, r.pivot, angle));
      if (!q) return;
      if (i == 0) arc.moveTo(*q);
      else arc.lineTo(*q);
    }
    painter.setPen(QPen(QColor(255, 210, 60, 200), 1.5));
    painter.drawPath(arc);
    const float shown = context.state->contraction(r.name);
    if (const auto q = context.viewport->project(face::rotateAboutX(front, r.pivot, shown))) painter.drawLine(*p, *q);
  }
}

}  // namespace avatara::editor
