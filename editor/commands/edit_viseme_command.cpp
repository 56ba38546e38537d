#include "editor/commands/edit_viseme_command.h"

#include "editor/commands/command_ids.h"
#include "editor/document/avatar_document.h"

namespace avatara::editor {

EditVisemeCommand::EditVisemeCommand(AvatarDocument* document, const face::Viseme& before, const face::Viseme& after, int gesture)
    : GestureCommand(document, "viseme " + std::to_string(before.id), before, after, gesture,
                     QStringLiteral("Edit viseme %1 (%2)").arg(before.id).arg(QString::fromStdString(before.name))) {}

int EditVisemeCommand::id() const { return kEditViseme; }

void EditVisemeCommand::apply(AvatarDocument& document, const face::Viseme& value) { document.replaceViseme(value); }

}  // namespace avatara::editor
