// Moving one of the skeleton markers the biped is fitted to. The moves of one drag merge.
#pragma once

#include <string>

#include <QUndoCommand>
#include <glm/vec3.hpp>

namespace avatara::editor {

class AvatarDocument;

class MoveMarkerCommand final : public QUndoCommand {
 public:
  MoveMarkerCommand(AvatarDocument* document, std::string marker, const glm::vec3& from, const glm::vec3& to, int gesture);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AvatarDocument* document_;
  std::string marker_;
  glm::vec3 from_, to_;
  int gesture_;
};

}  // namespace avatara::editor
