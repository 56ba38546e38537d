#include "editor/commands/add_muscle_command.h"

namespace avatara::editor {

AddMuscleCommand::AddMuscleCommand(AvatarDocument* document, const face::LinearMuscleSpec& muscle)
    : MuscleCommand(document, std::nullopt, muscle, QStringLiteral("Add muscle %1").arg(QString::fromStdString(muscle.muscle.name))) {}

}  // namespace avatara::editor
