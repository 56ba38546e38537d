// Changing a jaw's or an eyelid's pivot or angle limits (a drag of the pivot tool, or typed).
// The steps of one drag, or of one value typed, merge.
#pragma once

#include <QUndoCommand>

#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class AvatarDocument;

class EditRotatorCommand final : public QUndoCommand {
 public:
  EditRotatorCommand(AvatarDocument* document, const face::RotatorSpec& before, const face::RotatorSpec& after, int gesture = 0);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AvatarDocument* document_;
  int gesture_;
  face::RotatorSpec before_, after_;
};

}  // namespace avatara::editor
