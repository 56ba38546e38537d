#include "editor/commands/move_muscle_end_command.h"

#include "editor/commands/command_ids.h"

namespace avatara::editor {

namespace {

face::LinearMuscleSpec moved(face::LinearMuscleSpec spec, MuscleEnd end, const glm::vec3& to) {
  (end == MuscleEnd::Attachment ? spec.muscle.attachment : spec.muscle.insertion) = to;
  return spec;
}

QString describe(const face::LinearMuscleSpec& spec, MuscleEnd end) {
  return QStringLiteral("Move %1 of %2")
      .arg(end == MuscleEnd::Attachment ? QStringLiteral("attachment") : QStringLiteral("insertion"),
           QString::fromStdString(spec.muscle.name));
}

}  // namespace

MoveMuscleEndCommand::MoveMuscleEndCommand(AvatarDocument* document, const face::LinearMuscleSpec& muscle, MuscleEnd end,
                                           const glm::vec3& to, int gesture)
    : MuscleCommand(document, muscle, moved(muscle, end, to), describe(muscle, end), gesture), end_(end) {}

int MoveMuscleEndCommand::id() const { return kMoveMuscleEnd; }

bool MoveMuscleEndCommand::mergeWith(const QUndoCommand* other) {
  const auto* move = static_cast<const MoveMuscleEndCommand*>(other);
  return move->end_ == end_ && absorb(*move);
}

}  // namespace avatara::editor
