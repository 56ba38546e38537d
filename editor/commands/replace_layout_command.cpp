#include "editor/commands/replace_layout_command.h"

#include "editor/document/avatar_document.h"

namespace avatara::editor {

ReplaceLayoutCommand::ReplaceLayoutCommand(AvatarDocument* document, face::MuscleLayout after, const QString& text)
    : QUndoCommand(text), document_(document), before_(document->layout()), after_(std::move(after)) {}

void ReplaceLayoutCommand::redo() { document_->replaceLayout(after_); }
void ReplaceLayoutCommand::undo() { document_->replaceLayout(before_); }

}  // namespace avatara::editor
