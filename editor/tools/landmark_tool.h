// The avatar's landmarks (the nose tip, the mouth corners, the lids...), which frame the
// cameras and measure the face: drawn with their names; drag one along the skin (it snaps to
// the vertex under the cursor, as the description's near="..." does on loading) or, for a free
// point such as an eye's centre, on the plane facing the camera.
#pragma once

#include <string>

#include "editor/tools/tool.h"

namespace avatara::editor {

class LandmarkTool final : public Tool {
 public:
  LandmarkTool();
  bool mousePressed(ToolContext& context, QMouseEvent* event) override;
  bool mouseMoved(ToolContext& context, QMouseEvent* event) override;
  bool mouseReleased(ToolContext& context, QMouseEvent* event) override;
  void paint(ToolContext& context, QPainter& painter) override;

 private:
  std::string dragging_;
  int gesture_ = 0;
};

}  // namespace avatara::editor
