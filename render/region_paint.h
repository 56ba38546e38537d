// Painted regions (eyebrows, lips, the inside of the mouth) evaluated per pixel: the region's
// shapes, as written in the description, become code of the fragment shader (paintShader),
// which weighs each pixel's rest position and rest normal as the runtime weighs a vertex's
// (model::RegionShape::weight).
// A painted edge then follows the shape — an eyebrow's curve — instead of stepping from vertex
// to vertex of a mesh coarser than the paint. Regions with vertex lists or painted weights, or
// more than the shader holds, stay per vertex.
#pragma once

#include <cstdint>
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
  // The shader's size stays bounded; the region bits stay exact in a float attribute.
  static constexpr int kMaxRegions = 16, kMaxGroups = 64, kMaxShapes = 128;
  std::vector<glm::ivec4> regions;  // first group, group count
  std::vector<glm::vec3> colours;   // per region, in linear light
  std::vector<glm::ivec4> groups;   // first shape, shape count, 1 if it excludes
  std::vector<glm::ivec4> kinds;    // per shape: 0 box, 1 sphere, 2 ellipsoid, 3 half-space, 4 facing
  std::vector<glm::vec4> a, b;      // per shape: a.xyz and radius, b.xyz and falloff
  std::vector<std::string> regionIds;
};

// The painted regions of `mesh` the shader can evaluate, in the avatar's order.
FragmentPaint fragmentPaint(const model::Avatar& avatar, const model::MeshInstance& mesh);

// Per vertex of `mesh`: a bit for each region of `paint` (bit r for paint.regions[r]) that may
// paint some triangle around the vertex. Weighing every shape of every region costs a software
// renderer most of a frame, and a region covers a small part of the skin, so the shader weighs
// only the regions its triangle's provoking vertex names: a superset of those that reach the
// triangle, since every corner of a reached triangle carries its bits. The test is
// conservative: each shape's distance is 1-Lipschitz, so over a triangle it lies within the
// triangle's radius of its value at the centroid, and a facing shape's normals lie in the
// cone around their mean. A region is reached where an including group may weigh above 0 and
// no excluding group weighs 1 all over.
std::vector<std::uint32_t> paintReach(const FragmentPaint& paint, const model::MeshInstance& mesh);

// GLSL of `vec3 paintRegions(vec3 albedo)` for the fragment shader (shaders::avatarFragment),
// the shapes' values written in as constants: a shader made for one mesh's paint, with no
// uniform arrays to index and no branch on a shape's kind — under llvmpipe both cost each
// pixel every branch. Regions are weighed only where the flat `vPaintReach` has their bit.
std::string paintShader(const FragmentPaint& paint);

}  // namespace avatara::render
