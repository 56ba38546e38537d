// The body's skeleton markers and the biped fitted to them: markers as diamonds, the fitted
// joints as dots joined by their bones. Drag a marker to move it; click a joint to see its skin
// weights as a heat map on the mesh; Edit > Refit Skeleton fits the biped to the moved markers
// and recomputes the weights. Best seen in the body view (3).
#pragma once

#include <string>

#include <vector>

#include <QPointF>
#include <glm/vec3.hpp>

#include "editor/tools/tool.h"

namespace avatara::body {
struct Rig;
}

namespace avatara::editor {

class MarkerTool final : public Tool {
 public:
  MarkerTool();
  bool mousePressed(ToolContext& context, QMouseEvent* event) override;
  bool mouseMoved(ToolContext& context, QMouseEvent* event) override;
  bool mouseReleased(ToolContext& context, QMouseEvent* event) override;
  void paint(ToolContext& context, QPainter& painter) override;

 private:
  std::string dragging_;
  glm::vec3 from_{0.0f};
  QPointF press_;
  bool moved_ = false;
  int gesture_ = 0;
};

// The fitted joints' rest positions, in the order of the skeleton.
std::vector<glm::vec3> jointPositions(const body::Rig& rig);

}  // namespace avatara::editor
