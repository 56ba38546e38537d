// Changing a jaw's or an eyelid's pivot or angle limits (a drag of the pivot tool, or typed).
// The steps of one drag, or of one value typed, merge.
#pragma once

#include "editor/commands/gesture_command.h"
#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class EditRotatorCommand final : public GestureCommand<face::RotatorSpec> {
 public:
  EditRotatorCommand(AvatarDocument* document, const face::RotatorSpec& before, const face::RotatorSpec& after, int gesture = 0);
  int id() const override;

 protected:
  void apply(AvatarDocument& document, const face::RotatorSpec& value) override;
};

}  // namespace avatara::editor
