// The jaw's and the eyelids' pivots (paper eqs. 3–5): each drawn as a cross, the selected one
// with the arc of its angle limits about the x axis and its previewed angle. Click a pivot to
// select it, drag it to move it (on the plane facing the camera: pivots lie inside the head,
// where no surface is); the limits and the preview are in the rotators panel.
#pragma once

#include <string>

#include "editor/tools/tool.h"

namespace avatara::editor {

class PivotTool final : public Tool {
 public:
  PivotTool();
  QCursor cursor() const override { return Qt::SizeAllCursor; }
  bool mousePressed(ToolContext& context, QMouseEvent* event) override;
  bool mouseMoved(ToolContext& context, QMouseEvent* event) override;
  bool mouseReleased(ToolContext& context, QMouseEvent* event) override;
  void paint(ToolContext& context, QPainter& painter) override;

 private:
  std::string dragging_;
  int gesture_ = 0;
};

}  // namespace avatara::editor
