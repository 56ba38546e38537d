// Dragging a handle of the selected muscle's gizmo, shared by the select and muscle tools: the
// ends snap to the surface (V1 under it by the attachment depth), the radii and the zone angle
// follow the cursor on the plane through V1 facing the camera. A derived (mirrored) muscle
// edits the muscle it mirrors. Each move is a command; the moves of one drag merge.
#pragma once

#include <string>

#include <QPointF>

#include "editor/tools/tool.h"
#include "editor/viewport/muscle_gizmo.h"

namespace avatara::face {
struct LinearMuscleSpec;
}

namespace avatara::editor {

class MuscleDrag {
 public:
  // Starts if `point` is on a handle of the selected muscle.
  bool begin(ToolContext& context, const QPointF& point);
  void move(ToolContext& context, const QPointF& point);
  void end() { handle_ = MuscleHandle::None; }
  bool active() const { return handle_ != MuscleHandle::None; }

 private:
  MuscleHandle handle_ = MuscleHandle::None;
  int gesture_ = 0;
  std::string muscle_;
};

// The bound (drawn) muscle of that name, or null.
const face::LinearMuscleSpec* boundMuscle(const AvatarDocument& document, const std::string& name);
// The muscle whose line passes within `tolerance` pixels of a point, the nearest; empty if none.
std::string muscleAt(const ToolContext& context, const QPointF& point, double tolerance = 6.0);

}  // namespace avatara::editor
