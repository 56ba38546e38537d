// Changing the sphincter (orbicularis oris): its centre, semi-axes, elasticity or push.
#pragma once

#include <QUndoCommand>

#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class AvatarDocument;

class EditSphincterCommand final : public QUndoCommand {
 public:
  EditSphincterCommand(AvatarDocument* document, const face::SphincterSpec& before, const face::SphincterSpec& after,
                       int gesture = 0);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AvatarDocument* document_;
  int gesture_;
  face::SphincterSpec before_, after_;
};

}  // namespace avatara::editor
