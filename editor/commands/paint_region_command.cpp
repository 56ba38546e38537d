#include "editor/commands/paint_region_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

EditRegionCommand::EditRegionCommand(AvatarDocument* document, int gesture, std::optional<face::NamedRegion> before,
                                     face::NamedRegion after, const QString& text)
    : QUndoCommand(text), document_(document), gesture_(gesture), name_(after.name), before_(std::move(before)), after_(std::move(after)) {}

void EditRegionCommand::redo() { document_->replaceRegion(name_, after_); }
void EditRegionCommand::undo() { document_->replaceRegion(name_, before_); }
int EditRegionCommand::id() const { return kEditRegion; }

bool EditRegionCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const EditRegionCommand*>(other);
  if (edit->gesture_ != gesture_ || edit->name_ != name_) return false;
  after_ = edit->after_;
  setObsolete(before_ && *before_ == after_);
  return true;
}

PaintRegionCommand::PaintRegionCommand(AvatarDocument* document, int stroke, std::optional<face::NamedRegion> before,
                                       face::NamedRegion after)
    : EditRegionCommand(document, stroke, std::move(before), after,
                        QStringLiteral("Paint region %1").arg(QString::fromStdString(after.name))) {}

// Drags count down from -1000 so that they never share an id with a brush stroke (which count up).
MoveRegionShapeCommand::MoveRegionShapeCommand(AvatarDocument* document, int drag, face::NamedRegion before, face::NamedRegion after)
    : EditRegionCommand(document, -1000 - drag, std::move(before), after,
                        QStringLiteral("Move a shape of region %1").arg(QString::fromStdString(after.name))) {}

}  // namespace avatara::editor
