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
  // The same matrices copied to 64-byte-aligned storage, sixteen floats (column-major) apart,
  // for the SIMD paths' aligned loads.
  const float* palette;
  const glm::vec3* positions;
  const glm::vec3* normals;  // null: positions only
  glm::vec3* outPositions;
  glm::vec3* outNormals;
  std::size_t vertexCount;  // of each stream
  // The entries of each batch to skin, [first, last) clamped to its size: a job split among
  // threads gives each a share of every batch.
  std::size_t first = 0, last = SIZE_MAX;
  std::size_t end(const SkinWeights::Batch& batch) const { return std::min(last, batch.vertices.size()); }
};

void skinScalar(const SkinWeights::Batch& batch, int influences, const Streams& s);
void skinSse2(const SkinWeights::Batch& batch, int influences, const Streams& s);
void skinAvx2(const SkinWeights::Batch& batch, int influences, const Streams& s);    // needs AVX2 + FMA
void skinAvx512(const SkinWeights::Batch& batch, int influences, const Streams& s);  // needs AVX-512 F + VL, FMA

// Dual-quaternion skinning of one batch. `joints` holds each joint's unit dual quaternion as
// eight floats: the real part (x, y, z, w), then the dual part (x, y, z, w).
void skinDualQuaternionScalar(const SkinWeights::Batch& batch, int influences, const float* joints, const Streams& s);
// Which pairs of joints' rotations lie in opposite hemispheres this frame (`pairs[a·joints+b]`
// is 1 where the real parts' dot product is negative), so that a vertex's blend need not test
// each of its influences against its first. Null pairs: the kernel tests per vertex.
struct Opposites {
  const std::uint8_t* pairs = nullptr;
  std::size_t joints = 0;
};
// Eight vertices at a time across the lanes of AVX2 registers (the rest as the scalar path).
void skinDualQuaternionAvx2(const SkinWeights::Batch& batch, int influences, const float* joints, const Opposites& table,
                            const Streams& s);

}  // namespace avatara::body::kernels
