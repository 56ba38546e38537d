// Moving one of the skeleton markers the biped is fitted to. The moves of one drag merge.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "editor/commands/gesture_command.h"

namespace avatara::editor {

class MoveMarkerCommand final : public GestureCommand<glm::vec3> {
 public:
  MoveMarkerCommand(AvatarDocument* document, std::string marker, const glm::vec3& from, const glm::vec3& to, int gesture);
  int id() const override;

 protected:
  void apply(AvatarDocument& document, const glm::vec3& value) override;

 private:
  std::string marker_;
};

}  // namespace avatara::editor
