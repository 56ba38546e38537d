#include "editor/tools/region_shape_tool.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <QMouseEvent>
#include <QPainter>
#include <QUndoStack>
#include <glm/geometric.hpp>

#include "editor/commands/paint_region_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/viewport/viewport.h"

namespace avatara::editor {

namespace {

using Kind = model::RegionShape::Kind;

// The handles of a shape, in the scene; their order is what a grip's `handle` counts.
std::vector<glm::vec3> handlesOf(const model::RegionShape& s) {
  switch (s.kind) {
    case Kind::Sphere: return {s.a, s.a + glm::vec3(s.radius, 0.0f, 0.0f)};
    case Kind::Ellipsoid: return {s.a, s.a + glm::vec3(s.b.x, 0, 0), s.a + glm::vec3(0, s.b.y, 0), s.a + glm::vec3(0, 0, s.b.z)};
    case Kind::Box: return {s.a, s.b};
    case Kind::HalfSpace: return {s.a};
    default: return {};
  }
}

void moveHandle(model::RegionShape& s, int handle, const glm::vec3& to) {
  switch (s.kind) {
    case Kind::Sphere:
      if (handle == 0) s.a = to;
      else s.radius = std::max(1e-4f, glm::distance(to, s.a));
      break;
    case Kind::Ellipsoid:
      if (handle == 0) s.a = to;
      else s.b[handle - 1] = std::max(1e-4f, std::abs(to[handle - 1] - s.a[handle - 1]));
      break;
    case Kind::Box:
      // A corner stops at the other: min never passes max.
      if (handle == 0) s.a = glm::min(to, s.b);
      else s.b = glm::max(to, s.a);
      break;
    case Kind::HalfSpace: s.a = to; break;
    default: break;
  }
}

template <typename Visit>
void forEachShape(const face::NamedRegion& region, Visit visit) {
  for (const bool exclude : {false, true}) {
    const auto& groups = exclude ? region.definition.exclude : region.definition.include;
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (std::size_t s = 0; s < groups[g].shapes.size(); ++s) visit(exclude, g, s, groups[g].shapes[s]);
  }
}

}  // namespace

RegionShapeTool::RegionShapeTool()
    : Tool(QStringLiteral("shape"), QStringLiteral("Region shapes"), QKeySequence(Qt::Key_G),
           QStringLiteral("Drag the handles of the selected region's shapes (pick the region in the Regions panel)")) {}

bool RegionShapeTool::mousePressed(ToolContext& context, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  const face::NamedRegion* region = context.document->layout().findRegion(context.state->selectedRegion());
  if (!region) return false;
  double best = 9.0;
  grip_ = {};
  forEachShape(*region, [&](bool exclude, std::size_t g, std::size_t s, const model::RegionShape& shape) {
    const auto handles = handlesOf(shape);
    for (std::size_t h = 0; h < handles.size(); ++h)
      if (const auto p = context.viewport->project(handles[h])) {
        const double d = std::hypot(p->x() - event->position().x(), p->y() - event->position().y());
        if (d <= best) best = d, grip_ = {exclude, g, s, int(h)};
      }
  });
  if (grip_.handle < 0) return false;
  ++drag_;
  return true;
}

bool RegionShapeTool::mouseMoved(ToolContext& context, QMouseEvent* event) {
  if (grip_.handle < 0) return false;
  AvatarDocument& document = *context.document;
  const face::NamedRegion* region = document.layout().findRegion(context.state->selectedRegion());
  if (!region) return true;
  face::NamedRegion after = *region;
  auto& groups = grip_.exclude ? after.definition.exclude : after.definition.include;
  if (grip_.group >= groups.size() || grip_.shape >= groups[grip_.group].shapes.size()) return true;
  model::RegionShape& shape = groups[grip_.group].shapes[grip_.shape];
  const glm::vec3 anchor = handlesOf(shape)[std::size_t(grip_.handle)];
  moveHandle(shape, grip_.handle, context.viewport->onViewPlane(event->position(), anchor));
  if (!(after == *region)) document.undoStack()->push(new MoveRegionShapeCommand(&document, drag_, *region, after));
  return true;
}

bool RegionShapeTool::mouseReleased(ToolContext&, QMouseEvent*) {
  grip_ = {};
  return true;
}

void RegionShapeTool::paint(ToolContext& context, QPainter& painter) {
  const face::NamedRegion* region = context.document->layout().findRegion(context.state->selectedRegion());
  if (!region) return;
  painter.setRenderHint(QPainter::Antialiasing);
  const Viewport& view = *context.viewport;
  forEachShape(*region, [&](bool exclude, std::size_t, std::size_t, const model::RegionShape& s) {
    const QColor colour = exclude ? QColor(255, 120, 120) : QColor(200, 140, 255);
    painter.setPen(QPen(colour, 1.3, exclude ? Qt::DashLine : Qt::SolidLine));
    painter.setBrush(Qt::NoBrush);
    if (s.kind == Kind::Box) {
      // The twelve edges.
      for (int i = 0; i < 8; ++i)
        for (int axis = 0; axis < 3; ++axis) {
          if (i & (1 << axis)) continue;
          const int j = i | (1 << axis);
          auto corner = [&](int k) { return glm::vec3(k & 1 ? s.b.x : s.a.x, k & 2 ? s.b.y : s.a.y, k & 4 ? s.b.z : s.a.z); };
          const auto p = view.project(corner(i)), q = view.project(corner(j));
          if (p && q) painter.drawLine(*p, *q);
        }
    } else if (s.kind == Kind::Sphere || s.kind == Kind::Ellipsoid) {
      const glm::vec3 radii = s.kind == Kind::Sphere ? glm::vec3(s.radius) : s.b;
      // Its three principal outlines.
      for (int plane = 0; plane < 3; ++plane) {
        QPolygonF outline;
        for (int i = 0; i <= 40; ++i) {
          const float t = float(i) / 40.0f * 6.2831853f;
          glm::vec3 offset(0.0f);
          offset[(plane + 1) % 3] = radii[(plane + 1) % 3] * std::cos(t);
          offset[(plane + 2) % 3] = radii[(plane + 2) % 3] * std::sin(t);
          if (const auto p = view.project(s.a + offset)) outline << *p;
        }
        painter.drawPolyline(outline);
      }
    } else if (s.kind == Kind::HalfSpace) {
      const auto p = view.project(s.a), q = view.project(s.a + 0.02f * glm::normalize(s.b));
      if (p && q) painter.drawLine(*p, *q);  // the normal: the side that is outside
    }
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(colour);
    for (const glm::vec3& h : handlesOf(s))
      if (const auto p = view.project(h)) painter.drawRect(QRectF(p->x() - 4, p->y() - 4, 8, 8));
  });
}

}  // namespace avatara::editor
