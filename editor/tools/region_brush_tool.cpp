#include "editor/tools/region_brush_tool.h"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QUndoStack>
#include <glm/geometric.hpp>

#include "editor/commands/paint_region_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/viewport/viewport.h"
#include "runtime/geometry/mesh.h"

namespace avatara::editor {

std::vector<float> paintedWeights(const face::NamedRegion* region, std::size_t vertexCount) {
  std::vector<float> weights(vertexCount, 0.0f);
  if (!region) return weights;
  if (const model::RegionShape* painted = region->definition.painted())
    for (std::size_t i = 0; i < painted->vertices.size(); ++i)
      if (painted->vertices[i] < vertexCount) weights[painted->vertices[i]] = painted->weights[i];
  return weights;
}

face::NamedRegion withPaintedWeights(const face::NamedRegion* region, const std::string& name,
                                     const std::vector<float>& weights, const std::string& signature) {
  face::NamedRegion out = region ? *region : face::NamedRegion{name, {}};
  model::RegionShape shape;
  shape.kind = model::RegionShape::Kind::Painted;
  shape.signature = signature;
  for (std::size_t v = 0; v < weights.size(); ++v)
    if (weights[v] > 1e-4f) {
      shape.vertices.push_back(static_cast<std::uint32_t>(v));
      shape.weights.push_back(std::min(weights[v], 1.0f));
    }
  // The painted layer is an include group of its own: a union with the region's shapes.
  auto& include = out.definition.include;
  auto it = std::find_if(include.begin(), include.end(), [](const model::RegionGroup& g) {
    return g.shapes.size() == 1 && g.shapes[0].kind == model::RegionShape::Kind::Painted;
  });
  if (shape.vertices.empty()) {
    if (it != include.end()) include.erase(it);
  } else if (it != include.end()) {
    it->shapes[0] = std::move(shape);
  } else {
    include.push_back(model::RegionGroup{{std::move(shape)}});
  }
  return out;
}

RegionBrushTool::RegionBrushTool()
    : Tool(QStringLiteral("brush"), QStringLiteral("Region brush"), QKeySequence(Qt::Key_B),
           QStringLiteral("Paint the selected region's weights; the panel sets add, subtract or smooth, radius and strength")) {}

bool RegionBrushTool::mousePressed(ToolContext& context, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || context.state->selectedRegion().empty()) return false;
  if (!context.viewport->pick(event->position())) return false;
  painting_ = true;
  ++stroke_;
  dab(context, event->position());
  return true;
}

bool RegionBrushTool::mouseMoved(ToolContext& context, QMouseEvent* event) {
  cursor_ = event->position();
  if (painting_) dab(context, event->position());
  return true;  // the brush circle follows the cursor
}

bool RegionBrushTool::mouseReleased(ToolContext&, QMouseEvent*) {
  painting_ = false;
  return true;
}

void RegionBrushTool::dab(ToolContext& context, const QPointF& point) {
  AvatarDocument& document = *context.document;
  const auto hit = context.viewport->pick(point);
  if (!hit) return;
  const geometry::Mesh& mesh = document.avatar().meshAt(document.faceMesh())->mesh;
  const std::size_t n = mesh.positions.size();
  if (neighbours_.size() != n) {
    neighbours_.assign(n, {});
    for (const geometry::Triangle& t : mesh.triangles)
      for (int c = 0; c < 3; ++c) {
        neighbours_[t[c]].push_back(t[(c + 1) % 3]);
        neighbours_[t[c]].push_back(t[(c + 2) % 3]);
      }
  }
  const BrushSettings& brush = context.state->brush();
  const std::string& name = context.state->selectedRegion();
  const face::NamedRegion* region = document.layout().findRegion(name);
  std::vector<float> weights = paintedWeights(region, n);
  const std::vector<float> before = weights;

  // Centres in rest space: the vertex under the cursor, and its mirror image.
  std::vector<glm::vec3> centres{mesh.positions[hit->vertex]};
  if (brush.mirrorX) centres.push_back(face::mirrorPoint(centres[0], document.layout().symmetryX));
  const float inner = brush.radius * (1.0f - brush.falloff);
  for (const glm::vec3& c : centres)
    for (std::size_t v = 0; v < n; ++v) {
      const float d = glm::distance(mesh.positions[v], c);
      if (d >= brush.radius) continue;
      const float f = d <= inner ? 1.0f : 1.0f - (d - inner) / std::max(brush.radius - inner, 1e-6f);
      switch (brush.mode) {
        case BrushMode::Add: weights[v] = std::min(1.0f, weights[v] + brush.strength * f); break;
        case BrushMode::Subtract: weights[v] = std::max(0.0f, weights[v] - brush.strength * f); break;
        case BrushMode::Smooth: {
          float sum = 0.0f;
          for (std::uint32_t u : neighbours_[v]) sum += before[u];
          const float mean = neighbours_[v].empty() ? before[v] : sum / float(neighbours_[v].size());
          weights[v] = before[v] + (mean - before[v]) * std::min(1.0f, brush.strength * f);
          break;
        }
      }
    }
  if (weights == before) return;
  std::optional<face::NamedRegion> old;
  if (region) old = *region;
  document.undoStack()->push(
      new PaintRegionCommand(&document, stroke_, old, withPaintedWeights(region, name, weights, geometry::meshSignature(mesh))));
}

void RegionBrushTool::paint(ToolContext& context, QPainter& painter) {
  const auto hit = context.viewport->pick(cursor_);
  if (!hit) return;
  const double r = context.state->brush().radius * context.viewport->pixelsPerUnit(hit->point);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(255, 255, 255, 200), 1.2));
  painter.drawEllipse(cursor_, r, r);
  painter.setPen(QPen(QColor(255, 255, 255, 110), 1.0, Qt::DotLine));
  painter.drawEllipse(cursor_, r * (1.0 - context.state->brush().falloff), r * (1.0 - context.state->brush().falloff));
}

}  // namespace avatara::editor
