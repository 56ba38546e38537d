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

// How long the arrows of directions (a half-space's normal, a facing shape's direction) are
// drawn, in metres: long enough to grab at the face view.
constexpr float kArrow = 0.03f;

glm::vec3 perpendicularTo(const glm::vec3& d) {
  const glm::vec3 other = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  return glm::normalize(glm::cross(glm::cross(d, other), d));
}

glm::vec3 unit(const glm::vec3& v) { return glm::length(v) > 1e-6f ? glm::normalize(v) : glm::vec3(0, 0, 1); }

// The handles of a shape, in the scene; their order is what a grip's `handle` counts. A facing
// shape has no place of its own: its arrow stands at `anchor` (its group's other shapes, or the
// view's centre).
std::vector<glm::vec3> handlesOf(const model::RegionShape& s, const glm::vec3& anchor) {
  switch (s.kind) {
    case Kind::Sphere: return {s.a, s.a + glm::vec3(s.radius, 0.0f, 0.0f)};
    case Kind::Ellipsoid: return {s.a, s.a + glm::vec3(s.b.x, 0, 0), s.a + glm::vec3(0, s.b.y, 0), s.a + glm::vec3(0, 0, s.b.z)};
    case Kind::Box: return {s.a, s.b};
    case Kind::HalfSpace: return {s.a, s.a + kArrow * unit(s.b)};
    case Kind::Facing: {
      // The direction's tip, and a point on the cone of normals it accepts (cos = radius).
      const glm::vec3 d = unit(s.b);
      const float angle = std::acos(std::clamp(s.radius, -1.0f, 1.0f));
      return {anchor + kArrow * d, anchor + kArrow * (std::cos(angle) * d + std::sin(angle) * perpendicularTo(d))};
    }
    default: return {};
  }
}

void moveHandle(model::RegionShape& s, int handle, const glm::vec3& to, const glm::vec3& anchor) {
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
    case Kind::HalfSpace:
      if (handle == 0) s.a = to;
      else if (glm::distance(to, s.a) > 1e-5f) s.b = glm::normalize(to - s.a);  // turns the normal
      break;
    case Kind::Facing: {
      if (glm::distance(to, anchor) < 1e-5f) break;
      const glm::vec3 w = glm::normalize(to - anchor);
      if (handle == 0) s.b = w;
      else s.radius = std::clamp(glm::dot(w, unit(s.b)), -0.999f, 0.999f);  // the cone's edge: its cosine
      break;
    }
    default: break;
  }
}

// Where a group's facing shapes stand: the centre of its other shapes, else the view's centre.
glm::vec3 anchorOf(const model::RegionGroup& group, const glm::vec3& viewCentre) {
  glm::vec3 sum(0.0f);
  int count = 0;
  for (const model::RegionShape& shape : group.shapes) {
    if (shape.kind == Kind::Box) sum += 0.5f * (shape.a + shape.b), ++count;
    else if (shape.kind == Kind::Sphere || shape.kind == Kind::Ellipsoid || shape.kind == Kind::HalfSpace) sum += shape.a, ++count;
  }
  return count ? sum / float(count) : viewCentre;
}

template <typename Visit>
void forEachShape(const face::NamedRegion& region, const glm::vec3& viewCentre, Visit visit) {
  for (const bool exclude : {false, true}) {
    const auto& groups = exclude ? region.definition.exclude : region.definition.include;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const glm::vec3 anchor = anchorOf(groups[g], viewCentre);
      for (std::size_t s = 0; s < groups[g].shapes.size(); ++s) visit(exclude, g, s, groups[g].shapes[s], anchor);
    }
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
  forEachShape(*region, context.viewport->camera().target,
               [&](bool exclude, std::size_t g, std::size_t s, const model::RegionShape& shape, const glm::vec3& anchor) {
    const auto handles = handlesOf(shape, anchor);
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
  const glm::vec3 groupAnchor = anchorOf(groups[grip_.group], context.viewport->camera().target);
  model::RegionShape& shape = groups[grip_.group].shapes[grip_.shape];
  const glm::vec3 handle = handlesOf(shape, groupAnchor)[std::size_t(grip_.handle)];
  moveHandle(shape, grip_.handle, context.viewport->onViewPlane(event->position(), handle), groupAnchor);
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
  forEachShape(*region, view.camera().target,
               [&](bool exclude, std::size_t, std::size_t, const model::RegionShape& s, const glm::vec3& anchor) {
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
      const auto p = view.project(s.a), q = view.project(s.a + kArrow * unit(s.b));
      if (p && q) painter.drawLine(*p, *q);  // the normal: the side that is outside
    } else if (s.kind == Kind::Facing) {
      // The direction, and the rim of the cone of normals that face it.
      const glm::vec3 d = unit(s.b), side = perpendicularTo(d), other = glm::cross(d, side);
      const float angle = std::acos(std::clamp(s.radius, -1.0f, 1.0f));
      if (const auto p = view.project(anchor), q = view.project(anchor + kArrow * d); p && q) painter.drawLine(*p, *q);
      QPolygonF rim;
      for (int i = 0; i <= 40; ++i) {
        const float t = float(i) / 40.0f * 6.2831853f;
        const glm::vec3 edge = std::cos(angle) * d + std::sin(angle) * (std::cos(t) * side + std::sin(t) * other);
        if (const auto p = view.project(anchor + kArrow * edge)) rim << *p;
      }
      painter.drawPolyline(rim);
    }
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(colour);
    for (const glm::vec3& h : handlesOf(s, anchor))
      if (const auto p = view.project(h)) painter.drawRect(QRectF(p->x() - 4, p->y() - 4, 8, 8));
  });
}

}  // namespace avatara::editor
