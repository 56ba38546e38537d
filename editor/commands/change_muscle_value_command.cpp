#include "editor/commands/change_muscle_value_command.h"

#include "editor/commands/command_ids.h"

namespace avatara::editor {

namespace {

float& field(face::LinearMuscle& m, MuscleValue value) {
  switch (value) {
    case MuscleValue::ZoneAngle: return m.zoneAngle;
    case MuscleValue::InnerRadius: return m.innerRadius;
    case MuscleValue::OuterRadius: return m.outerRadius;
    case MuscleValue::Elasticity: return m.elasticity;
  }
  return m.elasticity;
}

face::LinearMuscleSpec changed(face::LinearMuscleSpec spec, MuscleValue value, float to) {
  field(spec.muscle, value) = to;
  return spec;
}

}  // namespace

const char* toString(MuscleValue value) {
  switch (value) {
    case MuscleValue::ZoneAngle: return "zone angle";
    case MuscleValue::InnerRadius: return "inner radius";
    case MuscleValue::OuterRadius: return "outer radius";
    case MuscleValue::Elasticity: return "elasticity";
  }
  return "value";
}

float valueOf(const face::LinearMuscle& muscle, MuscleValue value) {
  face::LinearMuscle copy = muscle;
  return field(copy, value);
}

ChangeMuscleValueCommand::ChangeMuscleValueCommand(AvatarDocument* document, const face::LinearMuscleSpec& muscle,
                                                   MuscleValue value, float to, int gesture)
    : MuscleCommand(document, muscle, changed(muscle, value, to),
                    QStringLiteral("Change %1 of %2").arg(toString(value), QString::fromStdString(muscle.muscle.name)), gesture),
      value_(value) {}

int ChangeMuscleValueCommand::id() const { return kChangeMuscleValue; }

bool ChangeMuscleValueCommand::mergeWith(const QUndoCommand* other) {
  const auto* change = static_cast<const ChangeMuscleValueCommand*>(other);
  return change->value_ == value_ && absorb(*change);
}

}  // namespace avatara::editor
