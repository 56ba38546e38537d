// Taking back the unsaved changes of a session that stopped (its recovery files): the layout,
// the expressions, the visemes, the markers and the landmarks as they were, as one step that
// can be undone.
#pragma once

#include <QUndoCommand>

#include "editor/document/avatar_document.h"

namespace avatara::editor {

class RecoverCommand final : public QUndoCommand {
 public:
  RecoverCommand(AvatarDocument* document, AvatarDocument::Recovered recovered);
  void undo() override;
  void redo() override;

 private:
  AvatarDocument* document_;
  face::MuscleLayout layoutBefore_;
  std::vector<face::Expression> expressionsBefore_;
  std::vector<face::Viseme> visemesBefore_;
  body::Markers markersBefore_;
  std::vector<model::Landmark> landmarksBefore_;
  AvatarDocument::Recovered recovered_;
};

}  // namespace avatara::editor
