// What the SIMD skinning kernels share (skinning_sse2/avx2/avx512.cpp). Each of those files is
// compiled for its own instruction set, so everything here has internal linkage: the linker
// must never merge one file's copy of an inline function (built, say, for AVX-512) into
// another's, which would then run it on a CPU without the instructions.
#pragma once

#include <cstdint>

#include "runtime/body/skinning_kernels.h"

namespace avatara::body::kernels {
namespace {

// One share of a batch with K influences as plain pointers, so that no store makes the
// compiler reload one from the job. The point streams are not restrict-qualified: a job may
// skin in place, each vertex read before it is written.
template <int K, bool Normals>
struct BatchStreams {
  BatchStreams(const SkinWeights::Batch& batch, const Streams& s)
      : first(s.first),
        end(s.end(batch)),
        palette(s.palette),
        positions(&s.positions->x),
        normals(Normals ? &s.normals->x : nullptr),
        outPositions(&s.outPositions->x),
        outNormals(Normals ? &s.outNormals->x : nullptr),
        vertices(batch.vertices.data()),
        joints(batch.joints.data() + s.first * K),
        weights(batch.weights.data() + s.first * K) {}

  // Calls skin(v, joints, weights) for each entry: v the first float of its vertex in each
  // point stream, its K joints and weights.
  template <class Skin>
  void forEach(const Skin& skin) const {
    const std::uint16_t* j = joints;
    const float* w = weights;
    for (std::size_t i = first; i < end; ++i, j += K, w += K) skin(3 * std::size_t(vertices[i]), j, w);
  }

  std::size_t first, end;  // entries [first, end) of the batch
  const float* palette;    // 64-byte aligned, 16 floats a joint
  const float* positions;
  const float* normals;
  float* outPositions;
  float* outNormals;
  const std::uint32_t* vertices;
  const std::uint16_t* joints;  // of entry `first`, K a vertex
  const float* weights;         // likewise
};

// Calls `skin.template operator()<K, Normals>()` for the batch's influence count (1-4) and
// whether normals are skinned: the kernels are specialised on both, without a branch per
// vertex.
template <class Skin>
void specialised(int influences, bool normals, const Skin& skin) {
  const auto forCount = [&]<bool Normals>() {
    switch (influences) {
      case 1: skin.template operator()<1, Normals>(); break;
      case 2: skin.template operator()<2, Normals>(); break;
      case 3: skin.template operator()<3, Normals>(); break;
      default: skin.template operator()<4, Normals>(); break;
    }
  };
  if (normals) forCount.template operator()<true>();
  else forCount.template operator()<false>();
}

}  // namespace
}  // namespace avatara::body::kernels
