// Mirroring on or off for one muscle. Off: the partner the runtime derived becomes a muscle of
// its own in the file, free to differ. On: the partner is derived again from this muscle (an
// explicit partner is removed), so editing one side edits both.
#pragma once

#include <string>

#include "editor/commands/replace_layout_command.h"

namespace avatara::editor {

class SetMirroringCommand final : public ReplaceLayoutCommand {
 public:
  SetMirroringCommand(AvatarDocument* document, const std::string& muscle, bool mirrored);
};

}  // namespace avatara::editor
