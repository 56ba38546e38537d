// Moving a muscle's attachment V1 or insertion V2 (a drag in the viewport, or typed).
#pragma once

#include "editor/commands/muscle_command.h"

namespace avatara::editor {

enum class MuscleEnd { Attachment, Insertion };

class MoveMuscleEndCommand final : public MuscleCommand {
 public:
  MoveMuscleEndCommand(AvatarDocument* document, const face::LinearMuscleSpec& muscle, MuscleEnd end, const glm::vec3& to,
                       int gesture);
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  MuscleEnd end_;
};

}  // namespace avatara::editor
