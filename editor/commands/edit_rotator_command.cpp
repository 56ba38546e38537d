#include "editor/commands/edit_rotator_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

EditRotatorCommand::EditRotatorCommand(AvatarDocument* document, const face::RotatorSpec& before, const face::RotatorSpec& after,
                                       int gesture)
    : QUndoCommand(QStringLiteral("Edit %1").arg(QString::fromStdString(before.rotator.name))),
      document_(document),
      gesture_(gesture),
      before_(before),
      after_(after) {}

void EditRotatorCommand::redo() { document_->replaceRotator(before_.rotator.name, after_); }
void EditRotatorCommand::undo() { document_->replaceRotator(before_.rotator.name, before_); }
int EditRotatorCommand::id() const { return kEditRotator; }

bool EditRotatorCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const EditRotatorCommand*>(other);
  if (edit->gesture_ != gesture_ || edit->before_.rotator.name != before_.rotator.name) return false;
  after_ = edit->after_;
  setObsolete(before_ == after_);
  return true;
}

}  // namespace avatara::editor
