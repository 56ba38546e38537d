// The shape of every edit of one linear muscle: its spec before and after (absent when the
// muscle does not exist on that side of the edit). Undo puts `before` back. A merge keeps the
// first `before` and the latest `after`, and a merged edit that returns the muscle to where it
// started is obsolete, so Qt drops it from the history.
#pragma once

#include <optional>
#include <string>

#include <QUndoCommand>

#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class AvatarDocument;

class MuscleCommand : public QUndoCommand {
 public:
  // Commands merge only within one gesture: the moves of one drag (each drag has its own id),
  // or the edits of one value typed or stepped in a panel (gesture 0).
  MuscleCommand(AvatarDocument* document, std::optional<face::LinearMuscleSpec> before,
                std::optional<face::LinearMuscleSpec> after, const QString& text, int gesture = 0);

  void undo() override;
  void redo() override;

  const std::string& muscle() const { return name_; }

 protected:
  // Takes `other`'s result if it edits the same muscle; true when merged.
  bool absorb(const MuscleCommand& other);

 private:
  AvatarDocument* document_;
  int gesture_;
  std::string name_;                  // the muscle's name before the edit
  std::optional<std::size_t> index_;  // its place in the layout, for removals undone
  std::optional<face::LinearMuscleSpec> before_, after_;
};

}  // namespace avatara::editor
