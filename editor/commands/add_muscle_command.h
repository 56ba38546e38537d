// A new linear muscle, as the muscle tool places it (with its mirror named, if mirroring).
#pragma once

#include "editor/commands/muscle_command.h"

namespace avatara::editor {

class AddMuscleCommand final : public MuscleCommand {
 public:
  AddMuscleCommand(AvatarDocument* document, const face::LinearMuscleSpec& muscle);
};

}  // namespace avatara::editor
