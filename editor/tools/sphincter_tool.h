// The sphincter around the lips (orbicularis oris): its ellipse in the face's x–y plane, with
// handles for the centre and the two semi-axes. Drag the centre to move it, an axis end to
// change that semi-axis; elasticity and push are in the rotators panel.
#pragma once

#include <string>

#include "editor/tools/tool.h"

namespace avatara::editor {

class SphincterTool final : public Tool {
 public:
  SphincterTool();
  QCursor cursor() const override { return Qt::SizeAllCursor; }
  bool mousePressed(ToolContext& context, QMouseEvent* event) override;
  bool mouseMoved(ToolContext& context, QMouseEvent* event) override;
  bool mouseReleased(ToolContext& context, QMouseEvent* event) override;
  void paint(ToolContext& context, QPainter& painter) override;

 private:
  enum class Handle { None, Centre, AxisX, AxisY } handle_ = Handle::None;
  std::string dragging_;
  int gesture_ = 0;
};

}  // namespace avatara::editor
