#include "render/region_paint.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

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

namespace {

// A GLSL float literal that reads back as the same float.
std::string literal(float value) {
  if (!std::isfinite(value)) value = 0.0f;  // region shapes are finite once parsed; be safe anyway
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", double(value));
  std::string out = text;
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

std::string literal(const glm::vec3& v) {
  return "vec3(" + literal(v.x) + ", " + literal(v.y) + ", " + literal(v.z) + ")";
}

glm::vec3 unit(const glm::vec3& v) {
  const float length = glm::length(v);
  return length > 0.0f ? v / length : glm::vec3(0.0f);
}

// Shape i's distance, as model::RegionShape::distance computes it (the helpers are the shader's).
std::string distance(const FragmentPaint& paint, std::size_t i) {
  const glm::vec3 a(paint.a[i]), b(paint.b[i]);
  switch (paint.kinds[i].x) {
    case 0: return "boxDistance(p, " + literal(a) + ", " + literal(b) + ")";
    case 1: return "(length(p - " + literal(a) + ") - " + literal(paint.a[i].w) + ")";
    case 2: return "((length((p - " + literal(a) + ") / " + literal(b) + ") - 1.0) * " + literal(std::min({b.x, b.y, b.z})) + ")";
    case 3: return "dot(p - " + literal(a) + ", " + literal(unit(b)) + ")";
    default: {
      std::string facing = literal(paint.a[i].w);  // built in steps: GCC 12 warns falsely of "(" + string
      facing.insert(0, 1, '(');
      return facing + " - dot(n, " + literal(unit(b)) + "))";
    }
  }
}

// Shape i's weight: 1 inside, falling smoothly to 0 over its falloff.
std::string weight(const FragmentPaint& paint, std::size_t i) {
  const float falloff = paint.b[i].w;
  if (falloff > 0.0f) return "(1.0 - smoothstep(0.0, " + literal(falloff) + ", " + distance(paint, i) + "))";
  return "step(" + distance(paint, i) + ", 0.0)";
}

}  // namespace

std::string paintShader(const FragmentPaint& paint) {
  std::string out = "vec3 paintRegions(vec3 albedo) {\n";
  if (!paint.regions.empty()) out += "  vec3 p = vRest;\n  vec3 n = normalize(vRestNormal);\n";
  for (std::size_t r = 0; r < paint.regions.size(); ++r) {
    const glm::ivec4& region = paint.regions[r];
    out += "  {  // " + paint.regionIds[r] + "\n";
    out += "    float included = 0.0, excluded = 0.0;\n";
    for (int g = region.x; g < region.x + region.y; ++g) {
      const glm::ivec4& group = paint.groups[std::size_t(g)];
      if (group.y == 0) continue;
      std::string w;
      for (int s = group.x; s < group.x + group.y; ++s)
        w = w.empty() ? weight(paint, std::size_t(s)) : "min(" + w + ",\n        " + weight(paint, std::size_t(s)) + ")";
      const char* into = group.z != 0 ? "excluded" : "included";
      out += std::string("    ") + into + " = max(" + into + ",\n        " + w + ");\n";
    }
    out += "    albedo = mix(albedo, " + literal(paint.colours[r]) + ", included * (1.0 - excluded));\n  }\n";
  }
  out += "  return albedo;\n}\n";
  return out;
}

}  // namespace avatara::render
