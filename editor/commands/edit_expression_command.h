// An expression of the knowledge base changed (an action unit's intensity), added or deleted.
// The moves of one slider drag merge; an edit that returns the expression to where it started
// is dropped.
#pragma once

#include <optional>
#include <string>

#include <QUndoCommand>

#include "runtime/face/face_knowledge.h"

namespace avatara::editor {

class AvatarDocument;

class EditExpressionCommand final : public QUndoCommand {
 public:
  EditExpressionCommand(AvatarDocument* document, std::optional<face::Expression> before, std::optional<face::Expression> after,
                        int gesture = 0);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AvatarDocument* document_;
  int gesture_;
  std::string name_;
  std::optional<std::size_t> index_;
  std::optional<face::Expression> before_, after_;
};

}  // namespace avatara::editor
