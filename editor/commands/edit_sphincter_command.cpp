#include "editor/commands/edit_sphincter_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

EditSphincterCommand::EditSphincterCommand(AvatarDocument* document, const face::SphincterSpec& before,
                                           const face::SphincterSpec& after, int gesture)
    : GestureCommand(document, before.muscle.name, before, after, gesture,
                     QStringLiteral("Edit %1").arg(QString::fromStdString(before.muscle.name))) {}

int EditSphincterCommand::id() const { return kEditSphincter; }

void EditSphincterCommand::apply(AvatarDocument& document, const face::SphincterSpec& value) {
  document.replaceSphincter(value.muscle.name, value);
}

}  // namespace avatara::editor
