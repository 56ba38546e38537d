#include "editor/commands/remove_muscle_command.h"

namespace avatara::editor {

RemoveMuscleCommand::RemoveMuscleCommand(AvatarDocument* document, const face::LinearMuscleSpec& muscle)
    : MuscleCommand(document, muscle, std::nullopt, QStringLiteral("Delete muscle %1").arg(QString::fromStdString(muscle.muscle.name))) {}

}  // namespace avatara::editor
