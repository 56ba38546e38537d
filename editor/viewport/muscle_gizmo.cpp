#include "editor/viewport/muscle_gizmo.h"

#include <cmath>
#include <limits>

#include <QPainter>
#include <QPainterPath>
#include <glm/geometric.hpp>

#include "editor/viewport/viewport.h"

namespace avatara::editor {

namespace {

glm::vec3 perpendicular(const glm::vec3& axis, const glm::vec3& preferred, const glm::vec3& fallback) {
  glm::vec3 p = preferred - glm::dot(preferred, axis) * axis;
  if (glm::length(p) < 1e-4f) p = fallback - glm::dot(fallback, axis) * axis;
  return glm::normalize(p);
}

double segmentDistance(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a;
  const double length2 = QPointF::dotProduct(ab, ab);
  const double t = length2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  const QPointF d = p - (a + t * ab);
  return std::hypot(d.x(), d.y());
}

}  // namespace

GizmoPoints gizmoPoints(const Viewport& viewport, const face::LinearMuscle& m) {
  GizmoPoints g;
  g.attachment = m.attachment;
  g.insertion = m.insertion;
  const glm::vec3 along = m.insertion - m.attachment;
  g.axis = glm::length(along) > 0.0f ? glm::normalize(along) : glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::vec3 right = viewport.camera().right(), up = viewport.camera().up();
  g.innerRadius = m.attachment + right * m.innerRadius;
  g.outerRadius = m.attachment + right * m.outerRadius;
  const glm::vec3 side = perpendicular(g.axis, up, right);
  g.zoneAngle = m.attachment + m.outerRadius * (std::cos(m.zoneAngle) * g.axis + std::sin(m.zoneAngle) * side);
  // K is the most a vertex moves (c = 1, on the axis, at the peak of the radial factor): shown
  // from V2 toward V1, where the insertion would be pulled at most.
  g.elasticity = m.insertion - g.axis * m.elasticity;
  return g;
}

MuscleHandle handleAt(const Viewport& viewport, const face::LinearMuscle& muscle, const QPointF& point, double tolerance) {
  const GizmoPoints g = gizmoPoints(viewport, muscle);
  const std::pair<MuscleHandle, glm::vec3> handles[] = {{MuscleHandle::Insertion, g.insertion},
                                                        {MuscleHandle::Attachment, g.attachment},
                                                        {MuscleHandle::Elasticity, g.elasticity},
                                                        {MuscleHandle::ZoneAngle, g.zoneAngle},
                                                        {MuscleHandle::InnerRadius, g.innerRadius},
                                                        {MuscleHandle::OuterRadius, g.outerRadius}};
  MuscleHandle best = MuscleHandle::None;
  double nearest = tolerance;
  for (const auto& [handle, at] : handles) {
    const auto p = viewport.project(at);
    if (!p) continue;
    const double d = std::hypot(p->x() - point.x(), p->y() - point.y());
    if (d <= nearest) {
      nearest = d;
      best = handle;
    }
  }
  return best;
}

double distanceToMuscle(const Viewport& viewport, const face::LinearMuscle& muscle, const QPointF& point) {
  const auto a = viewport.project(muscle.attachment), b = viewport.project(muscle.insertion);
  if (!a || !b) return std::numeric_limits<double>::max();
  return segmentDistance(point, *a, *b);
}

void paintMuscleGizmo(QPainter& painter, const Viewport& viewport, const face::LinearMuscle& m, GizmoStyle style) {
  const auto v1 = viewport.project(m.attachment), v2 = viewport.project(m.insertion);
  if (!v1 || !v2) return;
  painter.setRenderHint(QPainter::Antialiasing);
  const QColor line = style == GizmoStyle::Selected ? QColor(255, 210, 60)
                      : style == GizmoStyle::Mirrored ? QColor(150, 200, 255, 200)
                                                      : QColor(230, 230, 230, 95);
  // One-pixel pens wherever the look allows: Qt's raster engine draws them with its fast
  // cosmetic stroker, where a wider one is stroked into a path and filled, which for the large
  // rings costs milliseconds a frame.
  painter.setPen(QPen(line, style == GizmoStyle::Selected ? 2.0 : 1.0));
  painter.drawLine(*v1, *v2);
  const double dot = style == GizmoStyle::Selected ? 5.0 : 3.0;
  painter.setBrush(QColor(200, 120, 60));  // bone
  painter.drawEllipse(*v1, dot, dot);
  painter.setBrush(QColor(240, 90, 90));  // skin
  painter.drawEllipse(*v2, dot, dot);
  if (style != GizmoStyle::Selected) return;

  const GizmoPoints g = gizmoPoints(viewport, m);
  // Rs and Rf: spheres about V1, seen as rings.
  painter.setBrush(Qt::NoBrush);
  const double perUnit = viewport.pixelsPerUnit(m.attachment);
  painter.setPen(QPen(QColor(120, 220, 120, 200), 1.0, Qt::DashLine));
  painter.drawEllipse(*v1, m.innerRadius * perUnit, m.innerRadius * perUnit);
  painter.setPen(QPen(QColor(90, 170, 255, 200), 1.0, Qt::DashLine));
  painter.drawEllipse(*v1, m.outerRadius * perUnit, m.outerRadius * perUnit);
  // The cone: its rim at Rf and four of its edges.
  const glm::vec3 side = glm::normalize(g.zoneAngle - m.attachment - glm::dot(g.zoneAngle - m.attachment, g.axis) * g.axis);
  const glm::vec3 other = glm::cross(g.axis, side);
  const glm::vec3 centre = m.attachment + g.axis * (m.outerRadius * std::cos(m.zoneAngle));
  const float rim = m.outerRadius * std::sin(m.zoneAngle);
  QPainterPath path;
  for (int i = 0; i <= 48; ++i) {
    const float t = float(i) / 48.0f * 6.2831853f;
    const auto p = viewport.project(centre + rim * (std::cos(t) * side + std::sin(t) * other));
    if (!p) return;
    if (i == 0) path.moveTo(*p);
    else path.lineTo(*p);
  }
  painter.setPen(QPen(QColor(255, 210, 60, 170), 1.0));
  painter.drawPath(path);
  for (int i = 0; i < 4; ++i) {
    const float t = float(i) * 1.5707963f;
    if (const auto p = viewport.project(centre + rim * (std::cos(t) * side + std::sin(t) * other))) painter.drawLine(*v1, *p);
  }
  // Handles.
  auto handle = [&](const glm::vec3& at, const QColor& colour) {
    if (const auto p = viewport.project(at)) {
      painter.setPen(QPen(Qt::black, 1.0));
      painter.setBrush(colour);
      painter.drawRect(QRectF(p->x() - 4, p->y() - 4, 8, 8));
    }
  };
  // K: the pull's reach along the line, ending in a diamond.
  if (const auto k = viewport.project(g.elasticity)) {
    painter.setPen(QPen(QColor(230, 90, 230), 3.0, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(*v2, *k);
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(QColor(230, 90, 230));
    const QPointF diamond[] = {*k + QPointF(0, -5), *k + QPointF(5, 0), *k + QPointF(0, 5), *k + QPointF(-5, 0)};
    painter.drawPolygon(diamond, 4);
  }
  handle(g.innerRadius, QColor(120, 220, 120));
  handle(g.outerRadius, QColor(90, 170, 255));
  handle(g.zoneAngle, QColor(255, 210, 60));
}

}  // namespace avatara::editor
