// A region names the vertices of a mesh that a motion or render model acts on (the head, the
// lips, an eyelid, the inside of the mouth) with a weight per vertex in (0, 1]. Regions are
// written as shapes in the mesh's space rather than vertex ids, so that one description fits
// any mesh of similar proportions; explicit vertex lists are accepted too.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace avatara::model {

// One selecting shape. Inside it the weight is 1; it falls smoothly to 0 over `falloff`
// (mesh units) outside. Two kinds name vertices instead of space: a vertex list (weight 1)
// and painted weights, which belong to one mesh and carry its signature
// (geometry::meshSignature) so that they are refused on any other.
struct RegionShape {
  enum class Kind { Box, Sphere, Ellipsoid, HalfSpace, Facing, Vertices, Painted };
  Kind kind = Kind::Box;
  glm::vec3 a{0.0f};      // box min, sphere/ellipsoid centre, half-space point
  glm::vec3 b{0.0f};      // box max, ellipsoid radii, half-space outward normal, facing direction
  float radius = 0.0f;    // sphere radius; for Facing the least cosine between normal and direction
  float falloff = 0.0f;
  std::vector<std::uint32_t> vertices;  // Kind::Vertices and Kind::Painted, ascending
  std::vector<float> weights;           // Kind::Painted: parallel to vertices, in (0, 1]
  std::string signature;                // Kind::Painted: the mesh the weights were painted on

  bool operator==(const RegionShape&) const = default;

  // Signed distance outside the shape (≤ 0 inside), exact for box, sphere and half-space and
  // scaled by the smallest radius for an ellipsoid.
  float distance(const glm::vec3& p) const;
  // `normal` is the vertex's rest normal; only Facing looks at it (the two lips of a closed
  // mouth touch, but one faces down and the other up).
  float weight(const glm::vec3& p, const glm::vec3& normal, std::uint32_t vertex) const;
};

// All shapes of a group must hold (intersection).
struct RegionGroup {
  std::vector<RegionShape> shapes;
  bool operator==(const RegionGroup&) const = default;
  float weight(const glm::vec3& p, const glm::vec3& normal, std::uint32_t vertex) const;
};

struct RegionDefinition {
  std::vector<RegionGroup> include;  // union
  std::vector<RegionGroup> exclude;  // subtracted
  bool operator==(const RegionDefinition&) const = default;

  // The painted shape of the definition, if it has one (an include group of its own).
  const RegionShape* painted() const;
  // Max over the include groups times (1 − max over the exclude groups), at a point with its
  // normal (and vertex, for shapes that list vertices).
  float weight(const glm::vec3& p, const glm::vec3& normal, std::uint32_t vertex) const;
  // Whether some shape lists vertices or painted weights: then the weight is known at vertices
  // only, and between them is interpolated.
  bool perVertex() const;
};

struct Region {
  std::string id;
  std::string mesh;                       // id of the mesh the vertices belong to
  std::vector<std::uint32_t> vertices;    // ascending
  std::vector<float> weights;             // parallel to vertices, in (0, 1]
  std::string material;                   // optional: paint the region with this material
  // The shapes it was selected by, as written (the renderer evaluates a painted region's
  // shapes per pixel, so its edge does not step from vertex to vertex).
  RegionDefinition definition;

  bool contains(std::uint32_t vertex) const;
  float weightOf(std::uint32_t vertex) const;
};

// Evaluates a definition on a mesh's positions: weight = max over include groups, times
// (1 − max over exclude groups); vertices of weight 0 are left out.
// Where a definition's painted or listed vertices do not fit the mesh (an index past its end,
// or weights painted on a mesh of another signature): what is wrong, or empty.
std::string checkVertexShapes(const RegionDefinition& definition, std::size_t vertexCount,
                              const std::string& meshSignature);

Region selectRegion(const RegionDefinition& definition, std::span<const glm::vec3> positions,
                    std::span<const glm::vec3> normals);

}  // namespace avatara::model
