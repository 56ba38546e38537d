// One edit of a clip's units (split, merge, trim, annotate, a dragged sync point): undo puts
// the clip's units back as they were before it, redo as they were after it, each in one
// transaction that is refused if the clip is no longer as the command expects. A refused
// step is dropped from the history (made obsolete), the document having said why.
#pragma once

#include <QUndoCommand>

#include "motiondb/database.h"

namespace avatara::editor {

class MotionDocument;

class ClipEditCommand final : public QUndoCommand {
 public:
  // The edit has been applied already: the first redo does nothing.
  ClipEditCommand(MotionDocument* document, const QString& text, motiondb::ClipEdit edit);
  void undo() override;
  void redo() override;

 private:
  MotionDocument* document_;
  motiondb::ClipEdit edit_;
  bool applied_ = true;
};

}  // namespace avatara::editor
