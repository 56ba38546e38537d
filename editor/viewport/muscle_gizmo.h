// The gizmo of a linear muscle (paper §4.1) over the viewport: the attachment V1 (on bone) and
// the insertion V2 (in the skin) joined by the muscle's line, the cone of the zone angle Ω
// drawn as its rim at Rf, the radii Rs and Rf as rings about V1, and the elasticity K as the
// stretch of the line from V2 toward V1 that the insertion travels at full contraction, each
// with a handle to drag.
#pragma once

#include <optional>

#include <QPointF>
#include <glm/vec3.hpp>

#include "runtime/face/linear_muscle.h"

class QPainter;

namespace avatara::editor {

class Viewport;

enum class MuscleHandle { None, Attachment, Insertion, InnerRadius, OuterRadius, ZoneAngle, Elasticity };

struct GizmoPoints {
  glm::vec3 attachment, insertion, innerRadius, outerRadius, zoneAngle, elasticity;  // the handles, in the scene
  glm::vec3 axis;                                                         // unit, V1 → V2
};
GizmoPoints gizmoPoints(const Viewport& viewport, const face::LinearMuscle& muscle);

// The handle within `tolerance` pixels of a widget point, the nearest if several.
MuscleHandle handleAt(const Viewport& viewport, const face::LinearMuscle& muscle, const QPointF& point,
                      double tolerance = 9.0);
// How far (pixels) a point is from the muscle's line V1–V2 on screen: for picking a muscle.
double distanceToMuscle(const Viewport& viewport, const face::LinearMuscle& muscle, const QPointF& point);

enum class GizmoStyle { Plain, Selected, Mirrored };
void paintMuscleGizmo(QPainter& painter, const Viewport& viewport, const face::LinearMuscle& muscle, GizmoStyle style);

}  // namespace avatara::editor
