#include "editor/commands/move_marker_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

MoveMarkerCommand::MoveMarkerCommand(AvatarDocument* document, std::string marker, const glm::vec3& from, const glm::vec3& to,
                                     int gesture)
    : QUndoCommand(QStringLiteral("Move marker %1").arg(QString::fromStdString(marker))),
      document_(document),
      marker_(std::move(marker)),
      from_(from),
      to_(to),
      gesture_(gesture) {}

void MoveMarkerCommand::redo() { document_->replaceMarker(marker_, to_); }
void MoveMarkerCommand::undo() { document_->replaceMarker(marker_, from_); }
int MoveMarkerCommand::id() const { return kMoveMarker; }

bool MoveMarkerCommand::mergeWith(const QUndoCommand* other) {
  const auto* move = static_cast<const MoveMarkerCommand*>(other);
  if (move->gesture_ != gesture_ || move->marker_ != marker_) return false;
  to_ = move->to_;
  setObsolete(from_ == to_);
  return true;
}

}  // namespace avatara::editor
