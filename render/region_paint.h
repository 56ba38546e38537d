// Painted regions (eyebrows, lips, the inside of the mouth) evaluated per pixel: the region's
// shapes, as written in the description, go to the fragment shader, which weighs each pixel's
// rest position and rest normal as the runtime weighs a vertex's (model::RegionShape::weight).
// A painted edge then follows the shape — an eyebrow's curve — instead of stepping from vertex
// to vertex of a mesh coarser than the paint. Regions with vertex lists or painted weights, or
// more than the shader holds, stay per vertex.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "runtime/fwd.h"

namespace avatara::model {
struct MeshInstance;
}

namespace avatara::render {

struct FragmentPaint {
  static constexpr int kMaxRegions = 8, kMaxGroups = 24, kMaxShapes = 48;
  std::vector<glm::ivec4> regions;  // first group, group count
  std::vector<glm::vec3> colours;   // per region, in linear light
  std::vector<glm::ivec4> groups;   // first shape, shape count, 1 if it excludes
  std::vector<glm::ivec4> kinds;    // per shape: 0 box, 1 sphere, 2 ellipsoid, 3 half-space, 4 facing
  std::vector<glm::vec4> a, b;      // per shape: a.xyz and radius, b.xyz and falloff
  std::vector<std::string> regionIds;
};

// The painted regions of `mesh` the shader can evaluate, in the avatar's order.
FragmentPaint fragmentPaint(const model::Avatar& avatar, const model::MeshInstance& mesh);

}  // namespace avatara::render
