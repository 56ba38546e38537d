// Baked ambient occlusion: for each vertex, the cosine-weighted share of directions from which
// it is seen in the rest pose. Measured on the GPU by depth renders from many directions around
// the subject. Skin hidden at rest — the inside of the mouth, the folds of the lids — comes out
// near 0, so it stays dark when the jaw or a lid reveals it, on any mesh and without regions
// painted by hand; ears, nostrils and eye sockets get their soft shadows too.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "runtime/geometry/aabb.h"

class QOpenGLFunctions_3_3_Core;

namespace avatara::render {

// A range of a mesh's indices drawn with one texture, or none (0). Texels with alpha below
// one half do not occlude: the cornea over the iris lets light through.
struct OcclusionRange {
  unsigned firstIndex = 0;
  unsigned indexCount = 0;
  unsigned texture = 0;
};

struct OcclusionMesh {
  const std::vector<glm::vec3>* positions;
  const std::vector<glm::vec3>* normals;
  unsigned vao;  // positions at attribute 0, texture coordinates at 2, GL_UNSIGNED_INT indices
  std::vector<OcclusionRange> ranges;
};

struct OcclusionOptions {
  int directions = 48;
  int resolution = 512;
};

// Exposure per vertex (1 = open sky) for vertices inside `focus`; vertices outside get 1.
// The current context must be 3.3 core; the VAOs' position buffers must hold the rest pose.
std::vector<std::vector<float>> bakeExposure(QOpenGLFunctions_3_3_Core& gl, const std::vector<OcclusionMesh>& meshes,
                                             const geometry::Aabb& focus, const OcclusionOptions& options = {});

}  // namespace avatara::render
