// The analytic shapes of the selected region, with handles: a sphere's centre and radius, an
// ellipsoid's centre and its three radii, a box's two corners, a half-space's point. Shapes are
// written in space, so they fit any mesh of similar proportions; the region shows in violet as
// the runtime selects it, updated as a handle moves.
#pragma once

#include <cstddef>

#include "editor/tools/tool.h"

namespace avatara::editor {

class RegionShapeTool final : public Tool {
 public:
  RegionShapeTool();
  bool mousePressed(ToolContext& context, QMouseEvent* event) override;
  bool mouseMoved(ToolContext& context, QMouseEvent* event) override;
  bool mouseReleased(ToolContext& context, QMouseEvent* event) override;
  void paint(ToolContext& context, QPainter& painter) override;

 private:
  struct Grip {
    bool exclude = false;
    std::size_t group = 0, shape = 0;
    int handle = -1;  // which handle of the shape, -1: none
  } grip_;
  int drag_ = 0;
};

}  // namespace avatara::editor
