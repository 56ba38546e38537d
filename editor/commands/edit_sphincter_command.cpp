#include "editor/commands/edit_sphincter_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

EditSphincterCommand::EditSphincterCommand(AvatarDocument* document, const face::SphincterSpec& before,
                                           const face::SphincterSpec& after, int gesture)
    : QUndoCommand(QStringLiteral("Edit %1").arg(QString::fromStdString(before.muscle.name))),
      document_(document),
      gesture_(gesture),
      before_(before),
      after_(after) {}

void EditSphincterCommand::redo() { document_->replaceSphincter(before_.muscle.name, after_); }
void EditSphincterCommand::undo() { document_->replaceSphincter(before_.muscle.name, before_); }
int EditSphincterCommand::id() const { return kEditSphincter; }

bool EditSphincterCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const EditSphincterCommand*>(other);
  if (edit->gesture_ != gesture_ || edit->before_.muscle.name != before_.muscle.name) return false;
  after_ = edit->after_;
  setObsolete(before_ == after_);
  return true;
}

}  // namespace avatara::editor
