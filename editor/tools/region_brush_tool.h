// Painting a region's weights on the face (add, subtract, smooth; radius, strength, falloff;
// X-mirror), into the region selected in the regions panel. Weights are painted on the rest
// mesh's vertices and saved with the mesh's signature (docs/muscle-layout.md, <painted>), so a
// layout moved to another mesh refuses them instead of misapplying them.
#pragma once

#include <vector>

#include "editor/tools/tool.h"
#include "runtime/face/muscle_layout.h"

namespace avatara::editor {

class RegionBrushTool final : public Tool {
 public:
  RegionBrushTool();
  QCursor cursor() const override { return Qt::PointingHandCursor; }
  bool mousePressed(ToolContext& context, QMouseEvent* event) override;
  bool mouseMoved(ToolContext& context, QMouseEvent* event) override;
  bool mouseReleased(ToolContext& context, QMouseEvent* event) override;
  void paint(ToolContext& context, QPainter& painter) override;

 private:
  void dab(ToolContext& context, const QPointF& point);

  bool painting_ = false;
  int stroke_ = 0;
  QPointF cursor_;
  std::vector<std::vector<std::uint32_t>> neighbours_;  // of the face mesh, for smoothing
};

// The painted weights of a region (dense, one per vertex of the face mesh) and back.
std::vector<float> paintedWeights(const face::NamedRegion* region, std::size_t vertexCount);
face::NamedRegion withPaintedWeights(const face::NamedRegion* region, const std::string& name,
                                     const std::vector<float>& weights, const std::string& signature);

}  // namespace avatara::editor
