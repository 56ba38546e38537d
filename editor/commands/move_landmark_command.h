// Moving a landmark (snapped to the skin where it has a mesh). The moves of one drag merge.
#pragma once

#include <QUndoCommand>

#include "runtime/model/avatar.h"

namespace avatara::editor {

class AvatarDocument;

class MoveLandmarkCommand final : public QUndoCommand {
 public:
  MoveLandmarkCommand(AvatarDocument* document, const model::Landmark& before, const model::Landmark& after, int gesture);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AvatarDocument* document_;
  model::Landmark before_, after_;
  int gesture_;
};

}  // namespace avatara::editor
