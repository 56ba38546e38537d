// QUndoCommand ids of the commands that merge: repeated drags and slider moves on one thing
// become one step of the undo history.
#pragma once

namespace avatara::editor {

enum CommandId {
  kMoveMuscleEnd = 1,
  kChangeMuscleValue,
  kEditRegion,
  kEditRotator,
  kEditSphincter,
  kEditExpression,
  kMoveMarker,
  kMoveLandmark,
  kEditViseme,
};

}  // namespace avatara::editor
