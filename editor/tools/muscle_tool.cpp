#include "editor/tools/muscle_tool.h"

#include <QMouseEvent>
#include <QPainter>
#include <QUndoStack>
#include <glm/geometric.hpp>

#include "editor/commands/add_muscle_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/viewport/viewport.h"
#include "runtime/core/angles.h"

namespace avatara::editor {

MuscleTool::MuscleTool()
    : Tool(QStringLiteral("muscle"), QStringLiteral("Muscle"), QKeySequence(Qt::Key_M),
           QStringLiteral("Click the attachment (on bone, under the skin), then the insertion (on the skin)")) {}

void MuscleTool::deactivate(ToolContext&) { cancel(); }

bool MuscleTool::mousePressed(ToolContext& context, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  if (!attachment_ && drag_.begin(context, event->position())) return true;
  const auto hit = context.viewport->pick(event->position());
  if (!hit) return false;  // off the face: orbit
  if (!attachment_) {
    surface_ = hit->point;
    attachment_ = hit->point - hit->normal * context.state->attachmentDepth();
  } else {
    place(context, hit->point);
  }
  return true;
}

bool MuscleTool::mouseMoved(ToolContext& context, QMouseEvent* event) {
  cursor_ = event->position();
  if (drag_.active()) {
    drag_.move(context, event->position());
    return true;
  }
  return attachment_.has_value();  // the rubber band follows the cursor
}

bool MuscleTool::mouseReleased(ToolContext&, QMouseEvent*) {
  drag_.end();
  return true;
}

void MuscleTool::place(ToolContext& context, const glm::vec3& insertion) {
  AvatarDocument& document = *context.document;
  const glm::vec3 v1 = *attachment_;
  attachment_.reset();
  const float length = glm::distance(v1, insertion);
  if (length < 1e-4f) return;
  const float symmetry = document.layout().symmetryX;
  // A muscle on the symmetry plane has no partner; 1 mm either side counts as on it.
  const face::Side side = insertion.x > symmetry + 1e-3f   ? face::Side::Left
                          : insertion.x < symmetry - 1e-3f ? face::Side::Right
                                                           : face::Side::Centre;
  face::LinearMuscleSpec spec;
  spec.side = side;
  spec.muscle.name = document.freeName("muscle", side);
  spec.muscle.attachment = v1;
  spec.muscle.insertion = insertion;
  spec.muscle.zoneAngle = 30.0f * kDegree;
  spec.muscle.innerRadius = length;
  spec.muscle.outerRadius = 1.4f * length;
  spec.muscle.elasticity = 0.1f * length;  // ~6 mm of pull for a 6 cm muscle, as the sample's
  if (side != face::Side::Centre && context.state->mirrorNewMuscles()) spec.mirror = face::mirroredName(spec.muscle.name);
  document.undoStack()->push(new AddMuscleCommand(&document, spec));
  context.state->selectMuscle(spec.muscle.name);
}

void MuscleTool::paint(ToolContext& context, QPainter& painter) {
  if (!attachment_) return;
  const auto v1 = context.viewport->project(*attachment_);
  if (!v1) return;
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(255, 210, 60), 1.5, Qt::DashLine));
  painter.drawLine(*v1, cursor_);
  painter.setBrush(QColor(200, 120, 60));
  painter.drawEllipse(*v1, 5, 5);
  if (surface_)
    if (const auto s = context.viewport->project(*surface_)) {
      painter.setPen(QPen(QColor(255, 255, 255, 160), 1.0));
      painter.drawLine(*v1, *s);  // V1 lies under this skin point
    }
}

}  // namespace avatara::editor
