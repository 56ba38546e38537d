// Changing the sphincter (orbicularis oris): its centre, semi-axes, elasticity or push.
#pragma once

#include "editor/commands/gesture_command.h"
#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class EditSphincterCommand final : public GestureCommand<face::SphincterSpec> {
 public:
  EditSphincterCommand(AvatarDocument* document, const face::SphincterSpec& before, const face::SphincterSpec& after,
                       int gesture = 0);
  int id() const override;

 protected:
  void apply(AvatarDocument& document, const face::SphincterSpec& value) override;
};

}  // namespace avatara::editor
