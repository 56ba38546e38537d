// Moving a landmark (snapped to the skin where it has a mesh). The moves of one drag merge.
#pragma once

#include "editor/commands/gesture_command.h"
#include "runtime/model/avatar.h"

namespace avatara::editor {

class MoveLandmarkCommand final : public GestureCommand<model::Landmark> {
 public:
  MoveLandmarkCommand(AvatarDocument* document, const model::Landmark& before, const model::Landmark& after, int gesture);
  int id() const override;

 protected:
  void apply(AvatarDocument& document, const model::Landmark& value) override;
  bool same(const model::Landmark& a, const model::Landmark& b) const override { return a.position == b.position; }
};

}  // namespace avatara::editor
