#include "editor/commands/move_marker_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

MoveMarkerCommand::MoveMarkerCommand(AvatarDocument* document, std::string marker, const glm::vec3& from, const glm::vec3& to,
                                     int gesture)
    : GestureCommand(document, marker, from, to, gesture, QStringLiteral("Move marker %1").arg(QString::fromStdString(marker))),
      marker_(std::move(marker)) {}

int MoveMarkerCommand::id() const { return kMoveMarker; }

void MoveMarkerCommand::apply(AvatarDocument& document, const glm::vec3& value) { document.replaceMarker(marker_, value); }

}  // namespace avatara::editor
