#include "render/region_paint.h"

#include <algorithm>

#include <glm/exponential.hpp>
#include <glm/common.hpp>

#include "runtime/model/avatar.h"

namespace avatara::render {

namespace {

int kindCode(model::RegionShape::Kind kind) {
  using Kind = model::RegionShape::Kind;
  switch (kind) {
    case Kind::Box: return 0;
    case Kind::Sphere: return 1;
    case Kind::Ellipsoid: return 2;
    case Kind::HalfSpace: return 3;
    case Kind::Facing: return 4;
    case Kind::Vertices:
    case Kind::Painted: return -1;
  }
  return -1;
}

}  // namespace

FragmentPaint fragmentPaint(const model::Avatar& avatar, const model::MeshInstance& mesh) {
  FragmentPaint out;
  for (const model::Part& part : avatar.parts)
    for (const std::string& regionId : part.render.paintedRegions) {
      const model::Region* region = avatar.findRegion(regionId);
      const model::Material* material = region ? avatar.findMaterial(region->material) : nullptr;
      if (!material || region->mesh != mesh.id) continue;
      const model::RegionDefinition& definition = region->definition;
      std::size_t groups = 0, shapes = 0;
      bool analytic = !definition.include.empty();
      for (const auto* list : {&definition.include, &definition.exclude})
        for (const model::RegionGroup& group : *list) {
          ++groups, shapes += group.shapes.size();
          for (const model::RegionShape& shape : group.shapes) analytic = analytic && kindCode(shape.kind) >= 0;
        }
      if (!analytic || int(out.regions.size()) + 1 > FragmentPaint::kMaxRegions ||
          int(out.groups.size() + groups) > FragmentPaint::kMaxGroups || int(out.kinds.size() + shapes) > FragmentPaint::kMaxShapes)
        continue;
      out.regions.emplace_back(int(out.groups.size()), int(groups), 0, 0);
      out.colours.push_back(glm::pow(glm::clamp(material->diffuse, 0.0f, 1.0f), glm::vec3(2.2f)));
      out.regionIds.push_back(region->id);
      for (int exclude = 0; exclude < 2; ++exclude)
        for (const model::RegionGroup& group : exclude ? definition.exclude : definition.include) {
          out.groups.emplace_back(int(out.kinds.size()), int(group.shapes.size()), exclude, 0);
          for (const model::RegionShape& shape : group.shapes) {
            out.kinds.emplace_back(kindCode(shape.kind), 0, 0, 0);
            out.a.emplace_back(shape.a, shape.radius);
            out.b.emplace_back(shape.b, shape.falloff);
          }
        }
    }
  return out;
}

}  // namespace avatara::render
