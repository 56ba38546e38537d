#include "editor/commands/move_landmark_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

MoveLandmarkCommand::MoveLandmarkCommand(AvatarDocument* document, const model::Landmark& before, const model::Landmark& after,
                                         int gesture)
    : GestureCommand(document, before.name, before, after, gesture,
                     QStringLiteral("Move landmark %1").arg(QString::fromStdString(before.name))) {}

int MoveLandmarkCommand::id() const { return kMoveLandmark; }

void MoveLandmarkCommand::apply(AvatarDocument& document, const model::Landmark& value) { document.replaceLandmark(value); }

}  // namespace avatara::editor
