#include "editor/commands/muscle_command.h"

#include "editor/document/avatar_document.h"

namespace avatara::editor {

MuscleCommand::MuscleCommand(AvatarDocument* document, std::optional<face::LinearMuscleSpec> before,
                             std::optional<face::LinearMuscleSpec> after, const QString& text, int gesture)
    : QUndoCommand(text), document_(document), gesture_(gesture), before_(std::move(before)), after_(std::move(after)) {
  name_ = before_ ? before_->muscle.name : after_->muscle.name;
  index_ = document_->linearIndex(name_);
}

void MuscleCommand::redo() { document_->replaceLinear(name_, after_, index_); }

void MuscleCommand::undo() { document_->replaceLinear(after_ ? after_->muscle.name : name_, before_, index_); }

bool MuscleCommand::absorb(const MuscleCommand& other) {
  if (other.gesture_ != gesture_ || other.name_ != name_ || !after_ || !other.before_) return false;
  after_ = other.after_;
  setObsolete(before_ == after_);
  return true;
}

}  // namespace avatara::editor
