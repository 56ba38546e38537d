#include "runtime/model/region.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace avatara::model {

float RegionShape::distance(const glm::vec3& p) const {
  switch (kind) {
    case Kind::Box: {
      const glm::vec3 outside = glm::max(glm::max(a - p, p - b), glm::vec3(0.0f));
      const float inside = std::min({0.0f, std::max({a.x - p.x, p.x - b.x, a.y - p.y, p.y - b.y,
                                                     a.z - p.z, p.z - b.z})});
      return glm::length(outside) + inside;
    }
    case Kind::Sphere:
      return glm::length(p - a) - radius;
    case Kind::Ellipsoid: {
      const float scaled = glm::length((p - a) / b);
      return (scaled - 1.0f) * std::min({b.x, b.y, b.z});
    }
    case Kind::HalfSpace:
      return glm::dot(p - a, glm::normalize(b));
    case Kind::Facing:
    case Kind::Vertices:
    case Kind::Painted:
      return 0.0f;
  }
  return 0.0f;
}

float RegionShape::weight(const glm::vec3& p, const glm::vec3& normal, std::uint32_t vertex) const {
  if (kind == Kind::Vertices)
    return std::binary_search(vertices.begin(), vertices.end(), vertex) ? 1.0f : 0.0f;
  if (kind == Kind::Painted) {
    const auto it = std::lower_bound(vertices.begin(), vertices.end(), vertex);
    if (it == vertices.end() || *it != vertex) return 0.0f;
    return weights[static_cast<std::size_t>(it - vertices.begin())];
  }
  // Facing: "distance" is how far the cosine falls short of the least one allowed.
  const float d = kind == Kind::Facing ? radius - glm::dot(normal, glm::normalize(b)) : distance(p);
  if (d <= 0.0f) return 1.0f;
  if (falloff <= 0.0f || d >= falloff) return 0.0f;
  return 1.0f - glm::smoothstep(0.0f, falloff, d);
}

float RegionGroup::weight(const glm::vec3& p, const glm::vec3& normal, std::uint32_t vertex) const {
  float w = 1.0f;
  for (const RegionShape& shape : shapes) {
    w = std::min(w, shape.weight(p, normal, vertex));
    if (w == 0.0f) break;
  }
  return shapes.empty() ? 0.0f : w;
}

bool Region::contains(std::uint32_t vertex) const {
  return std::binary_search(vertices.begin(), vertices.end(), vertex);
}

float Region::weightOf(std::uint32_t vertex) const {
  auto it = std::lower_bound(vertices.begin(), vertices.end(), vertex);
  if (it == vertices.end() || *it != vertex) return 0.0f;
  return weights[static_cast<std::size_t>(it - vertices.begin())];
}

const RegionShape* RegionDefinition::painted() const {
  for (const RegionGroup& group : include)
    for (const RegionShape& shape : group.shapes)
      if (shape.kind == RegionShape::Kind::Painted) return &shape;
  return nullptr;
}

std::string checkVertexShapes(const RegionDefinition& definition, std::size_t vertexCount,
                              const std::string& meshSignature) {
  for (const auto* groups : {&definition.include, &definition.exclude})
    for (const RegionGroup& group : *groups)
      for (const RegionShape& shape : group.shapes) {
        if (shape.kind == RegionShape::Kind::Painted && shape.signature != meshSignature)
          return "its weights were painted on mesh " + shape.signature + ", not on this one (" + meshSignature +
                 "); repaint them, or use shapes, which fit any mesh";
        for (std::uint32_t v : shape.vertices)
          if (v >= vertexCount)
            return "it names vertex " + std::to_string(v) + " but the mesh has " + std::to_string(vertexCount);
      }
  return {};
}

float RegionDefinition::weight(const glm::vec3& p, const glm::vec3& normal, std::uint32_t vertex) const {
  float in = 0.0f;
  for (const RegionGroup& group : include) in = std::max(in, group.weight(p, normal, vertex));
  if (in == 0.0f) return 0.0f;
  float out = 0.0f;
  for (const RegionGroup& group : exclude) out = std::max(out, group.weight(p, normal, vertex));
  return in * (1.0f - out);
}

bool RegionDefinition::perVertex() const {
  for (const auto* groups : {&include, &exclude})
    for (const RegionGroup& group : *groups)
      for (const RegionShape& shape : group.shapes)
        if (shape.kind == RegionShape::Kind::Vertices || shape.kind == RegionShape::Kind::Painted) return true;
  return false;
}

Region selectRegion(const RegionDefinition& definition, std::span<const glm::vec3> positions,
                    std::span<const glm::vec3> normals) {
  Region region;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const auto vertex = static_cast<std::uint32_t>(i);
    const glm::vec3 normal = i < normals.size() ? normals[i] : glm::vec3(0.0f);
    const float w = definition.weight(positions[i], normal, vertex);
    if (w <= 0.0f) continue;
    region.vertices.push_back(vertex);
    region.weights.push_back(w);
  }
  return region;
}

}  // namespace avatara::model
