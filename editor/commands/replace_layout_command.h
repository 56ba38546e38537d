// An edit of several elements at once, as whole layouts before and after: turning a muscle's
// mirroring off (its partner becomes a muscle of its own) or on again, and recovering the
// unsaved changes of a session that crashed.
#pragma once

#include <QUndoCommand>

#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class AvatarDocument;

class ReplaceLayoutCommand : public QUndoCommand {
 public:
  ReplaceLayoutCommand(AvatarDocument* document, face::MuscleLayout after, const QString& text);
  void undo() override;
  void redo() override;

 private:
  AvatarDocument* document_;
  face::MuscleLayout before_, after_;
};

}  // namespace avatara::editor
