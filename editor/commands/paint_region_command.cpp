#include "editor/commands/paint_region_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

PaintRegionCommand::PaintRegionCommand(AvatarDocument* document, int stroke, std::optional<face::NamedRegion> before,
                                       face::NamedRegion after)
    : QUndoCommand(QStringLiteral("Paint region %1").arg(QString::fromStdString(after.name))),
      document_(document),
      stroke_(stroke),
      name_(after.name),
      before_(std::move(before)),
      after_(std::move(after)) {}

void PaintRegionCommand::redo() { document_->replaceRegion(name_, after_); }
void PaintRegionCommand::undo() { document_->replaceRegion(name_, before_); }
int PaintRegionCommand::id() const { return kPaintRegion; }

bool PaintRegionCommand::mergeWith(const QUndoCommand* other) {
  const auto* paint = static_cast<const PaintRegionCommand*>(other);
  if (paint->stroke_ != stroke_ || paint->name_ != name_) return false;
  after_ = paint->after_;
  setObsolete(before_ && *before_ == after_);
  return true;
}

}  // namespace avatara::editor
