#include "runtime/model/region_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <glm/geometric.hpp>

namespace avatara::model {

namespace {

using pugi::xml_node;

Result<RegionShape> readShape(const XmlFile& xml, xml_node node) {
  RegionShape shape;
  const std::string kind = node.name();
  AVATARA_CHECK(xml.allowChildren(node, {}));
  if (kind == "vertices") {
    AVATARA_CHECK(xml.allowAttributes(node, {}));
    shape.kind = RegionShape::Kind::Vertices;
    AVATARA_TRY(list, xml.indices(node));
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    shape.vertices = std::move(list);
    return shape;
  }
  if (kind == "painted") {
    // "vertex weight" pairs, as the editor's brush leaves them.
    AVATARA_CHECK(xml.allowAttributes(node, {"signature"}));
    shape.kind = RegionShape::Kind::Painted;
    AVATARA_TRY(signature, xml.text(node, "signature"));
    shape.signature = signature;
    std::vector<std::pair<std::uint32_t, float>> pairs;
    const std::string text = node.child_value();
    const char* p = text.c_str();
    while (true) {
      while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
      if (!*p) break;
      char* end = nullptr;
      const unsigned long vertex = std::strtoul(p, &end, 10);
      if (end == p || (*end != ' ' && *end != '\t' && *end != '\n' && *end != '\r'))
        return xml.error(node, "expected 'vertex weight' pairs, got '" + std::string(p, std::min<std::size_t>(std::strlen(p), 20)) + "'");
      p = end;
      const float weight = std::strtof(p, &end);
      if (end == p || !std::isfinite(weight) || !(weight > 0.0f) || weight > 1.0f)
        return xml.error(node, "vertex " + std::to_string(vertex) + " needs a weight in (0, 1]");
      if (vertex > 0xffffffffu) return xml.error(node, "vertex " + std::to_string(vertex) + " is out of range");
      pairs.emplace_back(static_cast<std::uint32_t>(vertex), weight);
      p = end;
    }
    std::sort(pairs.begin(), pairs.end());
    for (std::size_t i = 1; i < pairs.size(); ++i)
      if (pairs[i].first == pairs[i - 1].first)
        return xml.error(node, "vertex " + std::to_string(pairs[i].first) + " is painted twice");
    for (const auto& [vertex, weight] : pairs) {
      shape.vertices.push_back(vertex);
      shape.weights.push_back(weight);
    }
    return shape;
  }
  if (kind == "box") {
    AVATARA_CHECK(xml.allowAttributes(node, {"min", "max", "falloff"}));
    shape.kind = RegionShape::Kind::Box;
    AVATARA_TRY(lo, xml.vec3(node, "min"));
    AVATARA_TRY(hi, xml.vec3(node, "max"));
    if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) return xml.error(node, "'min' must not exceed 'max'");
    shape.a = lo;
    shape.b = hi;
  } else if (kind == "sphere") {
    AVATARA_CHECK(xml.allowAttributes(node, {"center", "radius", "falloff"}));
    shape.kind = RegionShape::Kind::Sphere;
    AVATARA_TRY(center, xml.vec3(node, "center"));
    AVATARA_TRY(radius, xml.number(node, "radius"));
    if (radius <= 0.0f) return xml.error(node, "attribute 'radius' must be positive");
    shape.a = center;
    shape.radius = radius;
  } else if (kind == "ellipsoid") {
    AVATARA_CHECK(xml.allowAttributes(node, {"center", "radii", "falloff"}));
    shape.kind = RegionShape::Kind::Ellipsoid;
    AVATARA_TRY(center, xml.vec3(node, "center"));
    AVATARA_TRY(radii, xml.vec3(node, "radii"));
    if (radii.x <= 0.0f || radii.y <= 0.0f || radii.z <= 0.0f)
      return xml.error(node, "attribute 'radii' must be three positive numbers");
    shape.a = center;
    shape.b = radii;
  } else if (kind == "halfspace") {
    AVATARA_CHECK(xml.allowAttributes(node, {"point", "normal", "falloff"}));
    shape.kind = RegionShape::Kind::HalfSpace;
    AVATARA_TRY(point, xml.vec3(node, "point"));
    AVATARA_TRY(normal, xml.vec3(node, "normal"));
    if (glm::length(normal) == 0.0f) return xml.error(node, "attribute 'normal' must not be zero");
    shape.a = point;
    shape.b = normal;
  } else if (kind == "facing") {
    AVATARA_CHECK(xml.allowAttributes(node, {"direction", "min-cosine", "falloff"}));
    shape.kind = RegionShape::Kind::Facing;
    AVATARA_TRY(direction, xml.vec3(node, "direction"));
    AVATARA_TRY(least, xml.number(node, "min-cosine", 0.0f));
    if (glm::length(direction) == 0.0f) return xml.error(node, "attribute 'direction' must not be zero");
    if (least < -1.0f || least > 1.0f) return xml.error(node, "attribute 'min-cosine' must be in [-1, 1]");
    shape.b = direction;
    shape.radius = least;
  } else {
    return errorAt(xml.path().string(), xml.lineOf(node),
                   "unknown element <" + kind +
                       "> (expected <box>, <sphere>, <ellipsoid>, <halfspace>, <facing>, <vertices> or <painted>)");
  }
  AVATARA_TRY(falloff, xml.number(node, "falloff", 0.0f));
  if (falloff < 0.0f) return xml.error(node, "attribute 'falloff' must not be negative");
  shape.falloff = falloff;
  return shape;
}

Result<RegionGroup> readGroup(const XmlFile& xml, xml_node node) {
  RegionGroup group;
  for (xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    AVATARA_TRY(shape, readShape(xml, child));
    group.shapes.push_back(std::move(shape));
  }
  if (group.shapes.empty()) return xml.error(node, "needs at least one shape");
  return group;
}

}  // namespace

Result<RegionDefinition> readRegionDefinition(const XmlFile& xml, xml_node node, std::size_t vertexCount) {
  // Shapes written directly inside the element form one include group.
  RegionDefinition definition;
  RegionGroup direct;
  for (xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::string_view name = child.name();
    if (name == "include" || name == "exclude") {
      AVATARA_CHECK(xml.allowAttributes(child, {}));
      AVATARA_TRY(group, readGroup(xml, child));
      (name == "include" ? definition.include : definition.exclude).push_back(std::move(group));
    } else {
      AVATARA_TRY(shape, readShape(xml, child));
      direct.shapes.push_back(std::move(shape));
    }
  }
  if (!direct.shapes.empty()) definition.include.push_back(std::move(direct));
  if (definition.include.empty()) return xml.error(node, "needs at least one shape or <include>");
  for (const auto* groups : {&definition.include, &definition.exclude})
    for (const RegionGroup& group : *groups)
      for (const RegionShape& shape : group.shapes)
        for (std::uint32_t v : shape.vertices)
          if (v >= vertexCount)
            return xml.error(node, "vertex " + std::to_string(v) + " is out of range (the mesh has " +
                                       std::to_string(vertexCount) + ")");
  return definition;
}

}  // namespace avatara::model
