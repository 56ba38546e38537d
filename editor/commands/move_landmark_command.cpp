#include "editor/commands/move_landmark_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

MoveLandmarkCommand::MoveLandmarkCommand(AvatarDocument* document, const model::Landmark& before, const model::Landmark& after,
                                         int gesture)
    : QUndoCommand(QStringLiteral("Move landmark %1").arg(QString::fromStdString(before.name))),
      document_(document),
      before_(before),
      after_(after),
      gesture_(gesture) {}

void MoveLandmarkCommand::redo() { document_->replaceLandmark(after_); }
void MoveLandmarkCommand::undo() { document_->replaceLandmark(before_); }
int MoveLandmarkCommand::id() const { return kMoveLandmark; }

bool MoveLandmarkCommand::mergeWith(const QUndoCommand* other) {
  const auto* move = static_cast<const MoveLandmarkCommand*>(other);
  if (move->gesture_ != gesture_ || move->before_.name != before_.name) return false;
  after_ = move->after_;
  setObsolete(before_.position == after_.position);
  return true;
}

}  // namespace avatara::editor
