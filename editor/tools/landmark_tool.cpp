#include "editor/tools/landmark_tool.h"

#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QUndoStack>

#include "editor/commands/move_landmark_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/viewport/viewport.h"

namespace avatara::editor {

LandmarkTool::LandmarkTool()
    : Tool(QStringLiteral("landmark"), QStringLiteral("Landmark"), QKeySequence(Qt::Key_L),
           QStringLiteral("Drag a landmark along the skin")) {}

bool LandmarkTool::mousePressed(ToolContext& context, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  double best = 8.0;
  dragging_.clear();
  for (const model::Landmark& l : context.document->landmarks())
    if (const auto p = context.viewport->project(l.position)) {
      const double d = std::hypot(p->x() - event->position().x(), p->y() - event->position().y());
      if (d <= best) best = d, dragging_ = l.name;
    }
  if (dragging_.empty()) return false;
  static int drags = 0;
  gesture_ = ++drags;
  return true;
}

bool LandmarkTool::mouseMoved(ToolContext& context, QMouseEvent* event) {
  if (dragging_.empty()) return false;
  AvatarDocument& document = *context.document;
  const model::Landmark* before = document.findLandmark(dragging_);
  if (!before) return true;
  model::Landmark after = *before;
  const model::MeshInstance* face = document.avatar().meshAt(document.faceMesh());
  if (before->vertex && before->mesh == face->id) {
    const auto hit = context.viewport->pick(event->position());
    if (!hit) return true;
    after.vertex = hit->vertex;
    after.position = face->mesh.positions[hit->vertex];  // the rest vertex, as loading snaps it
  } else {
    after.position = context.viewport->onViewPlane(event->position(), before->position);
  }
  if (after.position != before->position)
    document.undoStack()->push(new MoveLandmarkCommand(&document, *before, after, gesture_));
  return true;
}

bool LandmarkTool::mouseReleased(ToolContext&, QMouseEvent*) {
  dragging_.clear();
  return true;
}

void LandmarkTool::paint(ToolContext& context, QPainter& painter) {
  painter.setRenderHint(QPainter::Antialiasing);
  for (const model::Landmark& l : context.document->landmarks()) {
    const auto p = context.viewport->project(l.position);
    if (!p) continue;
    const bool active = l.name == dragging_;
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(active ? QColor(255, 210, 60) : QColor(80, 220, 230));
    painter.drawEllipse(*p, 4.0, 4.0);
    painter.setPen(QColor(235, 245, 250));
    painter.drawText(*p + QPointF(6, -5), QString::fromStdString(l.name));
  }
}

}  // namespace avatara::editor
