// Changing one of a linear muscle's values: Ω, Rs, Rf, K, or the region it is restricted to.
// Slider drags and spin-box steps on the same value merge into one step.
#pragma once

#include "editor/commands/muscle_command.h"

namespace avatara::editor {

enum class MuscleValue { ZoneAngle, InnerRadius, OuterRadius, Elasticity };
const char* toString(MuscleValue value);
float valueOf(const face::LinearMuscle& muscle, MuscleValue value);

class ChangeMuscleValueCommand final : public MuscleCommand {
 public:
  ChangeMuscleValueCommand(AvatarDocument* document, const face::LinearMuscleSpec& muscle, MuscleValue value, float to,
                           int gesture = 0);
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  MuscleValue value_;
};

}  // namespace avatara::editor
