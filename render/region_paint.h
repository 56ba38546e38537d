// Painted regions (eyebrows, lips, the inside of the mouth) evaluated per pixel: the region's
// shapes, as written in the description, become code of the fragment shader (paintShader),
// which weighs each pixel's rest position and rest normal as the runtime weighs a vertex's
// (model::RegionShape::weight).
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
  // The generated shader's size stays bounded.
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

// GLSL of `vec3 paintRegions(vec3 albedo)` for the fragment shader (shaders::avatarFragment),
// the shapes' values written in as constants: a shader made for one mesh's paint, with no
// uniform arrays to index and no branch on a shape's kind — under llvmpipe, which runs every
// branch of a pixel's shader under a mask, both cost each pixel every branch. Every region is
// weighed on every pixel of the mesh: gating it per triangle (a flat attribute of the regions
// that may reach it) cost llvmpipe more in interpolation than it saved.
std::string paintShader(const FragmentPaint& paint);

}  // namespace avatara::render
