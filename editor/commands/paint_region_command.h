// One brush stroke on a region's painted weights (the region is created by the first stroke).
// The dabs of a stroke merge into one step; a stroke that changes nothing is dropped.
#pragma once

#include <optional>
#include <string>

#include <QUndoCommand>

#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class AvatarDocument;

class PaintRegionCommand final : public QUndoCommand {
 public:
  PaintRegionCommand(AvatarDocument* document, int stroke, std::optional<face::NamedRegion> before, face::NamedRegion after);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AvatarDocument* document_;
  int stroke_;
  std::string name_;
  std::optional<face::NamedRegion> before_;
  face::NamedRegion after_;
};

}  // namespace avatara::editor
