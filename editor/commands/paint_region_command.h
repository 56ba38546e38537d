// A change of one region of the layout, as the region before and after (absent before: the
// region is new). One brush stroke, or one drag of a shape's handle, is one step: the changes
// of one gesture merge, and a gesture that changes nothing is dropped.
#pragma once

#include <optional>
#include <string>

#include <QUndoCommand>

#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class AvatarDocument;

class EditRegionCommand : public QUndoCommand {
 public:
  EditRegionCommand(AvatarDocument* document, int gesture, std::optional<face::NamedRegion> before, face::NamedRegion after,
                    const QString& text);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AvatarDocument* document_;
  int gesture_;
  std::string name_;
  std::optional<face::NamedRegion> before_;
  face::NamedRegion after_;
};

// A stroke of the region brush on a region's painted weights.
class PaintRegionCommand final : public EditRegionCommand {
 public:
  PaintRegionCommand(AvatarDocument* document, int stroke, std::optional<face::NamedRegion> before, face::NamedRegion after);
};

// A drag of a handle of one of a region's shapes (a sphere's centre, a box's corner...).
class MoveRegionShapeCommand final : public EditRegionCommand {
 public:
  MoveRegionShapeCommand(AvatarDocument* document, int drag, face::NamedRegion before, face::NamedRegion after);
};

}  // namespace avatara::editor
