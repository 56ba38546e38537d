#include "editor/tools/marker_tool.h"

#include <cmath>
#include <limits>
#include <optional>

#include <QMouseEvent>
#include <QPainter>
#include <QUndoStack>

#include "editor/commands/move_marker_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/viewport/viewport.h"
#include "runtime/body/rig.h"

namespace avatara::editor {

std::vector<glm::vec3> jointPositions(const body::Rig& rig) {
  std::vector<glm::mat4> model(rig.skeleton.size());
  const auto rest = body::restPose(rig.skeleton);
  body::localToModel(rig.skeleton, rest, model);
  std::vector<glm::vec3> positions;
  for (const glm::mat4& m : model) positions.emplace_back(m[3]);
  return positions;
}

MarkerTool::MarkerTool()
    : Tool(QStringLiteral("marker"), QStringLiteral("Marker"), QKeySequence(Qt::Key_K),
           QStringLiteral("Drag a skeleton marker; click a joint to see its skin weights; Edit > Refit Skeleton fits the biped again")) {}

bool MarkerTool::mousePressed(ToolContext& context, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !context.document->rig()) return false;
  const QPointF at = event->position();
  // How far on screen a point lies from the press (infinite behind the camera).
  auto offset = [&](const glm::vec3& p) {
    const auto q = context.viewport->project(p);
    return q ? std::hypot(q->x() - at.x(), q->y() - at.y()) : std::numeric_limits<double>::infinity();
  };
  press_ = at;
  moved_ = false;
  // The nearest marker within reach: a hand's finger markers crowd round its wrist's.
  const body::Markers& markers = context.document->markers();
  auto nearest = markers.end();
  double best = 8.0;
  for (auto it = markers.begin(); it != markers.end(); ++it)
    if (const double d = offset(it->second); d <= best) best = d, nearest = it;
  if (nearest != markers.end()) {
    dragging_ = nearest->first;
    from_ = nearest->second;
    static int drags = 0;
    gesture_ = ++drags;
    return true;
  }
  const body::Rig& rig = *context.document->rig();
  const std::vector<glm::vec3> joints = jointPositions(rig);
  std::optional<std::size_t> joint;
  best = 7.0;
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (const double d = offset(joints[j]); d <= best) best = d, joint = j;
  if (!joint) return false;
  context.state->selectJoint(rig.skeleton.joints[*joint].name);
  return true;
}

bool MarkerTool::mouseMoved(ToolContext& context, QMouseEvent* event) {
  if (dragging_.empty()) return false;
  // A click on a marker that does not move it selects the joint there (a joint sits on its
  // marker); only a drag moves the marker.
  if (!moved_ && std::hypot(event->position().x() - press_.x(), event->position().y() - press_.y()) < 3.0) return true;
  moved_ = true;
  AvatarDocument& document = *context.document;
  const auto it = document.markers().find(dragging_);
  if (it == document.markers().end()) return true;
  const glm::vec3 to = context.viewport->onViewPlane(event->position(), it->second);
  document.undoStack()->push(new MoveMarkerCommand(&document, dragging_, it->second, to, gesture_));
  return true;
}

bool MarkerTool::mouseReleased(ToolContext& context, QMouseEvent*) {
  if (!dragging_.empty() && !moved_ && context.document->rig()) {
    const body::Rig& rig = *context.document->rig();
    const std::vector<glm::vec3> joints = jointPositions(rig);
    double best = 8.0;
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (const auto q = context.viewport->project(joints[j])) {
        const double d = std::hypot(q->x() - press_.x(), q->y() - press_.y());
        if (d <= best) best = d, context.state->selectJoint(rig.skeleton.joints[j].name);
      }
  }
  dragging_.clear();
  return true;
}

void MarkerTool::paint(ToolContext& context, QPainter& painter) {
  const body::Rig* rig = context.document->rig();
  if (!rig) return;
  painter.setRenderHint(QPainter::Antialiasing);
  const std::vector<glm::vec3> joints = jointPositions(*rig);
  // Bones, then joints, then markers on top.
  painter.setPen(QPen(QColor(255, 255, 255, context.document->rigIsStale() ? 80 : 160), 1.5));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int parent = rig->skeleton.joints[j].parent;
    if (parent < 0) continue;
    const auto a = context.viewport->project(joints[std::size_t(parent)]), b = context.viewport->project(joints[j]);
    if (a && b) painter.drawLine(*a, *b);
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto p = context.viewport->project(joints[j]);
    if (!p) continue;
    const bool selected = rig->skeleton.joints[j].name == context.state->selectedJoint();
    painter.setPen(Qt::NoPen);
    painter.setBrush(selected ? QColor(255, 210, 60) : QColor(120, 200, 255));
    painter.drawEllipse(*p, selected ? 5.0 : 3.0, selected ? 5.0 : 3.0);
    if (selected) {
      painter.setPen(Qt::white);
      painter.drawText(*p + QPointF(8, -6), QString::fromStdString(rig->skeleton.joints[j].name));
    }
  }
  for (const auto& [name, position] : context.document->markers()) {
    const auto p = context.viewport->project(position);
    if (!p) continue;
    QPolygonF diamond;
    diamond << *p + QPointF(0, -6) << *p + QPointF(6, 0) << *p + QPointF(0, 6) << *p + QPointF(-6, 0);
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(name == dragging_ ? QColor(255, 210, 60) : QColor(90, 230, 120));
    painter.drawPolygon(diamond);
  }
}

}  // namespace avatara::editor
