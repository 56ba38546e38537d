// A triangle mesh on the file's real vertices. Positions are the shared vertices of the source
// file (not one per face corner): muscles, regions and skin weights are defined on them.
// Texture coordinates live on triangle corners, because one vertex on a UV seam has several.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "runtime/geometry/aabb.h"

namespace avatara::geometry {

using Triangle = std::array<std::uint32_t, 3>;

struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // one per position; see computeVertexNormals
  std::vector<Triangle> triangles;     // indices into positions
  std::vector<glm::vec2> cornerUvs;    // 3 per triangle, or empty
  std::size_t sourceFaceCount = 0;     // polygons in the file before triangulation

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return triangles.size(); }
  bool hasUvs() const { return cornerUvs.size() == 3 * triangles.size() && !triangles.empty(); }
  Aabb bounds() const { return Aabb::of(positions); }
};

// Area-weighted vertex normals from the triangles (the cross product's length is twice the
// area, so summing unnormalised face normals weights by area). Vertices on no triangle get +z.
void computeVertexNormals(const std::vector<glm::vec3>& positions,
                          const std::vector<Triangle>& triangles, std::vector<glm::vec3>& normals);

// Each vertex's share of the surface: a third of the area of every triangle round it (0 for a
// vertex on none). Statistics over a skin taken by area rather than by vertex are not pulled
// toward where it is modelled densely (a face beside a neck).
std::vector<float> vertexAreas(std::span<const glm::vec3> positions, std::span<const Triangle> triangles);

// The value below which half the total weight lies (`values` paired with their weights,
// reordered); 0 for none.
float weightedMedian(std::vector<std::pair<float, float>>& valuesAndWeights);

// Names a mesh's topology: "<vertices>v<triangles>t-<FNV-1a of the triangles' indices>". Data
// tied to vertex ids (painted weights) carries it, so that it is refused on another mesh
// rather than silently misapplied; a mesh only moved or deformed keeps its signature.
std::string meshSignature(const Mesh& mesh);

// Checks the invariants every consumer relies on; returns what is wrong, or empty.
std::string validate(const Mesh& mesh);

}  // namespace avatara::geometry
