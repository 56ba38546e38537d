#include "editor/tools/muscle_drag.h"

#include <algorithm>
#include <cmath>

#include <QUndoStack>
#include <glm/geometric.hpp>

#include "editor/commands/change_muscle_value_command.h"
#include "editor/commands/move_muscle_end_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/viewport/viewport.h"
#include "runtime/core/angles.h"

namespace avatara::editor {

const face::LinearMuscleSpec* boundMuscle(const AvatarDocument& document, const std::string& name) {
  for (const face::LinearMuscleSpec& spec : document.boundLinear())
    if (spec.muscle.name == name) return &spec;
  return nullptr;
}

std::string muscleAt(const ToolContext& context, const QPointF& point, double tolerance) {
  std::string best;
  double nearest = tolerance;
  for (const face::LinearMuscleSpec& spec : context.document->boundLinear()) {
    const double d = distanceToMuscle(*context.viewport, spec.muscle, point);
    if (d <= nearest) {
      nearest = d;
      best = spec.muscle.name;
    }
  }
  return best;
}

bool MuscleDrag::begin(ToolContext& context, const QPointF& point) {
  const face::LinearMuscleSpec* spec = boundMuscle(*context.document, context.state->selectedMuscle());
  if (!spec) return false;
  handle_ = handleAt(*context.viewport, spec->muscle, point);
  muscle_ = spec->muscle.name;
  static int drags = 0;
  gesture_ = ++drags;
  return active();
}

void MuscleDrag::move(ToolContext& context, const QPointF& point) {
  AvatarDocument& document = *context.document;
  const face::LinearMuscleSpec* drawn = boundMuscle(document, muscle_);
  const auto owner = document.ownerOf(muscle_);
  if (!drawn || !owner) return;
  const face::LinearMuscleSpec owned = *document.findLinear(owner->name);
  const face::LinearMuscle& m = drawn->muscle;
  const float symmetry = document.layout().symmetryX;
  auto toOwner = [&](const glm::vec3& p) { return owner->mirrored ? face::mirrorPoint(p, symmetry) : p; };
  QUndoStack* undo = document.undoStack();

  switch (handle_) {
    case MuscleHandle::Attachment:
    case MuscleHandle::Insertion: {
      const bool attachment = handle_ == MuscleHandle::Attachment;
      glm::vec3 to;
      if (const auto hit = context.viewport->pick(point)) {
        to = attachment ? hit->point - hit->normal * context.state->attachmentDepth() : hit->point;
      } else {
        to = context.viewport->onViewPlane(point, attachment ? m.attachment : m.insertion);
      }
      const glm::vec3 other = attachment ? m.insertion : m.attachment;
      if (glm::distance(to, other) < 1e-4f) return;  // the runtime refuses V1 = V2
      undo->push(new MoveMuscleEndCommand(&document, owned, attachment ? MuscleEnd::Attachment : MuscleEnd::Insertion, toOwner(to),
                                         gesture_));
      break;
    }
    case MuscleHandle::InnerRadius:
    case MuscleHandle::OuterRadius: {
      const float r = glm::distance(context.viewport->onViewPlane(point, m.attachment), m.attachment);
      // Rs < Rf is kept while dragging: the ring being dragged stops short of the other.
      if (handle_ == MuscleHandle::InnerRadius)
        undo->push(new ChangeMuscleValueCommand(&document, owned, MuscleValue::InnerRadius,
                                                std::clamp(r, 1e-3f, m.outerRadius * 0.95f), gesture_));
      else
        undo->push(new ChangeMuscleValueCommand(&document, owned, MuscleValue::OuterRadius,
                                                std::max(r, m.innerRadius * 1.05f), gesture_));
      break;
    }
    case MuscleHandle::ZoneAngle: {
      const glm::vec3 w = context.viewport->onViewPlane(point, m.attachment) - m.attachment;
      if (glm::length(w) < 1e-6f) return;
      const glm::vec3 axis = glm::normalize(m.insertion - m.attachment);
      const float angle = std::acos(std::clamp(glm::dot(glm::normalize(w), axis), -1.0f, 1.0f));
      undo->push(new ChangeMuscleValueCommand(&document, owned, MuscleValue::ZoneAngle,
                                              std::clamp(angle, 1.0f * kDegree, 179.0f * kDegree), gesture_));
      break;
    }
    case MuscleHandle::Elasticity: {
      // Along the line: how far from V2 toward V1 the pointer is, on the view plane through V2.
      const glm::vec3 axis = glm::normalize(m.insertion - m.attachment);
      const float k = glm::dot(m.insertion - context.viewport->onViewPlane(point, m.insertion), axis);
      const float most = std::max(glm::distance(m.insertion, m.attachment), m.elasticity);
      undo->push(new ChangeMuscleValueCommand(&document, owned, MuscleValue::Elasticity, std::clamp(k, 1e-4f, most), gesture_));
      break;
    }
    case MuscleHandle::None: break;
  }
}

}  // namespace avatara::editor
