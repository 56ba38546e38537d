#include "editor/tools/sphincter_tool.h"

#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QUndoStack>

#include "editor/commands/edit_sphincter_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/viewport/viewport.h"

namespace avatara::editor {

SphincterTool::SphincterTool()
    : Tool(QStringLiteral("sphincter"), QStringLiteral("Orbicularis"), QKeySequence(Qt::Key_O),
           QStringLiteral("Drag the sphincter's centre or the ends of its axes; elasticity and push are in the Rotators panel")) {}

bool SphincterTool::mousePressed(ToolContext& context, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  for (const face::SphincterSpec& spec : context.document->layout().sphincters) {
    const face::SphincterMuscle& m = spec.muscle;
    const std::pair<Handle, glm::vec3> handles[] = {{Handle::AxisX, m.center + glm::vec3(m.semiAxes.x, 0.0f, 0.0f)},
                                                    {Handle::AxisY, m.center + glm::vec3(0.0f, m.semiAxes.y, 0.0f)},
                                                    {Handle::Centre, m.center}};
    for (const auto& [handle, at] : handles) {
      const auto p = context.viewport->project(at);
      if (p && std::hypot(p->x() - event->position().x(), p->y() - event->position().y()) <= 9.0) {
        handle_ = handle;
        dragging_ = m.name;
        context.state->selectRotator(m.name);
        static int drags = 0;
        gesture_ = ++drags;
        return true;
      }
    }
  }
  return false;
}

bool SphincterTool::mouseMoved(ToolContext& context, QMouseEvent* event) {
  if (handle_ == Handle::None) return false;
  AvatarDocument& document = *context.document;
  const face::SphincterSpec* spec = document.findSphincter(dragging_);
  if (!spec) return true;
  face::SphincterSpec after = *spec;
  const glm::vec3 at = context.viewport->onViewPlane(event->position(), spec->muscle.center);
  switch (handle_) {
    case Handle::Centre: after.muscle.center = at; break;
    case Handle::AxisX: after.muscle.semiAxes.x = std::max(1e-3f, std::abs(at.x - spec->muscle.center.x)); break;
    case Handle::AxisY: after.muscle.semiAxes.y = std::max(1e-3f, std::abs(at.y - spec->muscle.center.y)); break;
    case Handle::None: break;
  }
  document.undoStack()->push(new EditSphincterCommand(&document, *spec, after, gesture_));
  return true;
}

bool SphincterTool::mouseReleased(ToolContext&, QMouseEvent*) {
  handle_ = Handle::None;
  return true;
}

void SphincterTool::paint(ToolContext& context, QPainter& painter) {
  painter.setRenderHint(QPainter::Antialiasing);
  for (const face::SphincterSpec& spec : context.document->layout().sphincters) {
    const face::SphincterMuscle& m = spec.muscle;
    QPainterPath ellipse;
    for (int i = 0; i <= 48; ++i) {
      const float t = float(i) / 48.0f * 6.2831853f;
      const auto p = context.viewport->project(m.center + glm::vec3(m.semiAxes.x * std::cos(t), m.semiAxes.y * std::sin(t), 0.0f));
      if (!p) return;
      if (i == 0) ellipse.moveTo(*p);
      else ellipse.lineTo(*p);
    }
    const bool selected = m.name == context.state->selectedRotator();
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(selected ? QColor(255, 210, 60) : QColor(255, 140, 200), selected ? 2.0 : 1.4));
    painter.drawPath(ellipse);
    painter.setPen(QPen(Qt::black, 1.0));
    for (const glm::vec3& at : {m.center, m.center + glm::vec3(m.semiAxes.x, 0.0f, 0.0f), m.center + glm::vec3(0.0f, m.semiAxes.y, 0.0f)})
      if (const auto p = context.viewport->project(at)) {
        painter.setBrush(QColor(255, 140, 200));
        painter.drawRect(QRectF(p->x() - 4, p->y() - 4, 8, 8));
      }
  }
}

}  // namespace avatara::editor
