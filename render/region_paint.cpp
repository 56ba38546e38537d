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

// A triangle, as far as a shape can tell: the sphere around its corners and the cone around
// its corners' normals.
struct TriangleBounds {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  glm::vec3 axis{0.0f};   // the normals' mean direction
  float spread = 0.0f;    // the largest angle from it to a corner's normal, radians
  bool normalsUnbounded = false;
};

// Bounds of shape `i`'s distance (as the shader weighs it, model::RegionShape::weight) over
// the triangle: the least and the most. A weight is 1 at distance ≤ 0 and falls to 0 at the
// falloff.
struct DistanceBounds {
  float least, most;
};

DistanceBounds distanceBounds(const FragmentPaint& paint, std::size_t i, const TriangleBounds& t) {
  const glm::vec3 a(paint.a[i]), b(paint.b[i]);
  float d = 0.0f;  // at the centre
  switch (paint.kinds[i].x) {
    case 0: {
      const glm::vec3 outside = glm::max(glm::max(a - t.centre, t.centre - b), glm::vec3(0.0f));
      const glm::vec3 lo = a - t.centre, hi = t.centre - b;
      d = glm::length(outside) + std::min(0.0f, std::max({lo.x, hi.x, lo.y, hi.y, lo.z, hi.z}));
      break;
    }
    case 1: d = glm::length(t.centre - a) - paint.a[i].w; break;
    case 2: d = (glm::length((t.centre - a) / b) - 1.0f) * std::min({b.x, b.y, b.z}); break;
    case 3: d = glm::dot(t.centre - a, glm::normalize(b)); break;
    default: {
      // Facing: the cosine falls short of the least allowed by radius − dot(n, b̂), where n
      // lies within the normals' cone.
      constexpr float kPi = 3.14159265f;
      if (t.normalsUnbounded) return {-2.0f, 2.0f};
      const float towards = std::acos(std::clamp(glm::dot(t.axis, glm::normalize(b)), -1.0f, 1.0f));
      return {paint.a[i].w - std::cos(std::max(0.0f, towards - t.spread)),
              paint.a[i].w - std::cos(std::min(kPi, towards + t.spread))};
    }
  }
  return {d - t.radius, d + t.radius};
}

constexpr float kSlack = 1e-4f;  // rounding between these bounds and the shader's arithmetic

// Whether every shape of the group may weigh above 0 somewhere in the triangle.
bool groupMayReach(const FragmentPaint& paint, const glm::ivec4& group, const TriangleBounds& t) {
  if (group.y == 0) return false;
  for (int s = group.x; s < group.x + group.y; ++s) {
    const float falloff = std::max(paint.b[std::size_t(s)].w, 0.0f);
    const float least = distanceBounds(paint, std::size_t(s), t).least;
    if (falloff > 0.0f ? least >= falloff + kSlack : least > kSlack) return false;
  }
  return true;
}

// Whether every shape of the group weighs 1 all over the triangle.
bool groupCovers(const FragmentPaint& paint, const glm::ivec4& group, const TriangleBounds& t) {
  if (group.y == 0) return false;
  for (int s = group.x; s < group.x + group.y; ++s)
    if (distanceBounds(paint, std::size_t(s), t).most > -kSlack) return false;
  return true;
}

}  // namespace

std::vector<std::uint32_t> paintReach(const FragmentPaint& paint, const model::MeshInstance& instance) {
  const geometry::Mesh& mesh = instance.mesh;
  std::vector<std::uint32_t> reach(mesh.vertexCount(), 0u);
  if (paint.regions.empty()) return reach;
  for (const auto& triangle : mesh.triangles) {
    TriangleBounds t;
    glm::vec3 normals(0.0f);
    bool degenerate = false;
    for (int c = 0; c < 3; ++c) {
      t.centre += mesh.positions[triangle[c]] / 3.0f;
      const glm::vec3 n = mesh.normals[triangle[c]];
      degenerate = degenerate || !(glm::dot(n, n) > 1e-12f);
      if (!degenerate) normals += glm::normalize(n);
    }
    for (int c = 0; c < 3; ++c) t.radius = std::max(t.radius, glm::length(mesh.positions[triangle[c]] - t.centre));
    t.normalsUnbounded = degenerate || glm::length(normals) < 1e-3f;
    if (!t.normalsUnbounded) {
      t.axis = glm::normalize(normals);
      for (int c = 0; c < 3; ++c)
        t.spread = std::max(t.spread, std::acos(std::clamp(glm::dot(t.axis, glm::normalize(mesh.normals[triangle[c]])), -1.0f, 1.0f)));
      t.normalsUnbounded = t.spread >= 1.5f;  // beyond a hemisphere's reach, the cone bound fails
    }
    // A region paints where one of its including groups weighs above 0 and no excluding group
    // weighs 1.
    std::uint32_t regions = 0;
    for (std::size_t r = 0; r < paint.regions.size(); ++r) {
      const glm::ivec4& region = paint.regions[r];
      bool included = false, excluded = false;
      for (int g = region.x; g < region.x + region.y; ++g) {
        const glm::ivec4& group = paint.groups[std::size_t(g)];
        if (group.z == 0) included = included || groupMayReach(paint, group, t);
        else excluded = excluded || groupCovers(paint, group, t);
      }
      if (included && !excluded) regions |= 1u << r;
    }
    for (int c = 0; c < 3; ++c) reach[triangle[c]] |= regions;
  }
  return reach;
}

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
    // A loop that runs once or not at all, not an if: llvmpipe runs an if's body under a mask
    // even when no pixel takes it, but skips a loop that none enters.
    out += "  for (int reached = (vPaintReach >> " + std::to_string(r) + ") & 1; reached != 0; reached = 0) {  // " +
           paint.regionIds[r] + "\n";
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
