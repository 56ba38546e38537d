// Select and orbit: a click on a muscle's line selects it, a drag on its handles edits it, a
// drag anywhere else turns the view.
#pragma once

#include "editor/tools/muscle_drag.h"
#include "editor/tools/tool.h"

namespace avatara::editor {

class SelectTool final : public Tool {
 public:
  SelectTool();
  bool mousePressed(ToolContext& context, QMouseEvent* event) override;
  bool mouseMoved(ToolContext& context, QMouseEvent* event) override;
  bool mouseReleased(ToolContext& context, QMouseEvent* event) override;

 private:
  MuscleDrag drag_;
};

}  // namespace avatara::editor
