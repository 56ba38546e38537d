// The per-path linear blend skinning kernels behind SkinningJob (skinning.cpp dispatches).
// Each skins one batch of vertices that all have K influences.
#pragma once

#include <algorithm>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/body/skin_weights.h"

namespace avatara::body::kernels {

struct Streams {
  const glm::mat4* matrices;
  const glm::vec3* positions;
  const glm::vec3* normals;  // null: positions only
  glm::vec3* outPositions;
  glm::vec3* outNormals;
  // The entries of each batch to skin, [first, last) clamped to its size: a job split among
  // threads gives each a share of every batch.
  std::size_t first = 0, last = SIZE_MAX;
  std::size_t end(const SkinWeights::Batch& batch) const { return std::min(last, batch.vertices.size()); }
};

void skinScalar(const SkinWeights::Batch& batch, int influences, const Streams& s);
void skinSse2(const SkinWeights::Batch& batch, int influences, const Streams& s);
void skinAvx2(const SkinWeights::Batch& batch, int influences, const Streams& s);  // needs AVX2 + FMA

// Dual-quaternion skinning of one batch. `joints` holds each joint's unit dual quaternion as
// eight floats: the real part (x, y, z, w), then the dual part (x, y, z, w).
void skinDualQuaternionScalar(const SkinWeights::Batch& batch, int influences, const float* joints, const Streams& s);
// Eight vertices at a time across the lanes of AVX2 registers (the rest as the scalar path).
void skinDualQuaternionAvx2(const SkinWeights::Batch& batch, int influences, const float* joints, const Streams& s);

}  // namespace avatara::body::kernels
