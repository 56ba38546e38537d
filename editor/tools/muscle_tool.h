// Placing a linear muscle (paper §4.1): click the attachment V1 — placed under the skin along
// the inverse normal by the attachment depth, on bone — then the insertion V2 on the skin. The
// muscle gets Rs = |V1V2| (the strongest pull at the insertion), Rf = 1.4 Rs, Ω = 30°, and a
// mirrored partner across the symmetry plane unless mirroring is off. Handles of the selected
// muscle drag as with the select tool; Escape forgets a placed V1.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "editor/tools/muscle_drag.h"
#include "editor/tools/tool.h"

namespace avatara::editor {

class MuscleTool final : public Tool {
 public:
  MuscleTool();
  QCursor cursor() const override { return Qt::CrossCursor; }
  void deactivate(ToolContext& context) override;
  bool mousePressed(ToolContext& context, QMouseEvent* event) override;
  bool mouseMoved(ToolContext& context, QMouseEvent* event) override;
  bool mouseReleased(ToolContext& context, QMouseEvent* event) override;
  void paint(ToolContext& context, QPainter& painter) override;
  void cancel() { attachment_.reset(); }
  bool placing() const { return attachment_.has_value(); }

 private:
  void place(ToolContext& context, const glm::vec3& insertion);

  MuscleDrag drag_;
  std::optional<glm::vec3> attachment_, surface_;  // V1 and the skin point it was placed under
  QPointF cursor_;
};

}  // namespace avatara::editor
