#include "editor/commands/edit_expression_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

namespace {

QString describe(const std::optional<face::Expression>& before, const std::optional<face::Expression>& after) {
  const QString name = QString::fromStdString(before ? before->name : after->name);
  if (!before) return QStringLiteral("Add expression %1").arg(name);
  if (!after) return QStringLiteral("Delete expression %1").arg(name);
  return QStringLiteral("Change expression %1").arg(name);
}

}  // namespace

EditExpressionCommand::EditExpressionCommand(AvatarDocument* document, std::optional<face::Expression> before,
                                             std::optional<face::Expression> after, int gesture)
    : QUndoCommand(describe(before, after)), document_(document), gesture_(gesture), before_(std::move(before)), after_(std::move(after)) {
  name_ = before_ ? before_->name : after_->name;
  index_ = document_->expressionIndex(name_);
}

void EditExpressionCommand::redo() { document_->replaceExpression(name_, after_, index_); }
void EditExpressionCommand::undo() { document_->replaceExpression(name_, before_, index_); }
int EditExpressionCommand::id() const { return kEditExpression; }

bool EditExpressionCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const EditExpressionCommand*>(other);
  if (edit->gesture_ != gesture_ || edit->name_ != name_ || !before_ || !after_ || !edit->after_) return false;
  after_ = edit->after_;
  setObsolete(before_->sameAs(*after_));
  return true;
}

}  // namespace avatara::editor
