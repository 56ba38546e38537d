#include "editor/commands/clip_edit_command.h"

#include "editor/document/motion_document.h"

namespace avatara::editor {

ClipEditCommand::ClipEditCommand(MotionDocument* document, const QString& text, motiondb::ClipEdit edit)
    : QUndoCommand(text), document_(document), edit_(std::move(edit)) {}

void ClipEditCommand::undo() {
  if (!document_->restore(edit_.after, edit_.before)) setObsolete(true);
  applied_ = false;
}

void ClipEditCommand::redo() {
  if (applied_) return;
  if (!document_->restore(edit_.before, edit_.after)) setObsolete(true);
  applied_ = true;
}

}  // namespace avatara::editor
