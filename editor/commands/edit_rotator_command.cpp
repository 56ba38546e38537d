#include "editor/commands/edit_rotator_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

EditRotatorCommand::EditRotatorCommand(AvatarDocument* document, const face::RotatorSpec& before, const face::RotatorSpec& after,
                                       int gesture)
    : GestureCommand(document, before.rotator.name, before, after, gesture,
                     QStringLiteral("Edit %1").arg(QString::fromStdString(before.rotator.name))) {}

int EditRotatorCommand::id() const { return kEditRotator; }

void EditRotatorCommand::apply(AvatarDocument& document, const face::RotatorSpec& value) {
  document.replaceRotator(value.rotator.name, value);
}

}  // namespace avatara::editor
