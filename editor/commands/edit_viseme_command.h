// Changing a viseme's action units or channels (its sliders in the face dock). The steps of
// one slider drag merge; a drag that ends where it began is dropped.
#pragma once

#include "editor/commands/gesture_command.h"
#include "runtime/face/face_knowledge.h"

namespace avatara::editor {

class EditVisemeCommand final : public GestureCommand<face::Viseme> {
 public:
  EditVisemeCommand(AvatarDocument* document, const face::Viseme& before, const face::Viseme& after, int gesture = 0);
  int id() const override;

 protected:
  void apply(AvatarDocument& document, const face::Viseme& value) override;
  bool same(const face::Viseme& a, const face::Viseme& b) const override { return a.sameAs(b); }
};

}  // namespace avatara::editor
