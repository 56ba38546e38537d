// Deleting a linear muscle (and so its mirrored partner); undo puts it back in its place.
#pragma once

#include "editor/commands/muscle_command.h"

namespace avatara::editor {

class RemoveMuscleCommand final : public MuscleCommand {
 public:
  RemoveMuscleCommand(AvatarDocument* document, const face::LinearMuscleSpec& muscle);
};

}  // namespace avatara::editor
