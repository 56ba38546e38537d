// Linear blend skinning with SSE2, the x86-64 baseline: blend the four columns of the joint
// matrices by weight, then transform the position (and normal) once.
//
// Written for the instruction count, since the loop is bound by it rather than by memory: the
// palette is the job's 64-byte-aligned copy, so each column's load folds into its multiply; a
// vertex's four weights are one load and four shuffles; every stream is a local, so no store
// makes the compiler reload a pointer from the job. (The points may be skinned in place: each
// is read before it is written, so the point streams are not restrict-qualified.)
#include <emmintrin.h>

#include "runtime/body/skinning_kernels.h"

namespace avatara::body::kernels {

namespace {

inline void store3(float* out, __m128 v) {
  _mm_storel_pi(reinterpret_cast<__m64*>(out), v);
  _mm_store_ss(out + 2, _mm_movehl_ps(v, v));
}

// Lane L of v in every lane. pshufd writes a register of its own where shufps would need a
// copy first.
template <int L>
inline __m128 splat(__m128 v) {
  return _mm_castsi128_ps(_mm_shuffle_epi32(_mm_castps_si128(v), L * 0x55));
}

// A point's x, y, z (and whatever follows them in the last lane). Reading four floats is one
// load, but past the last point of the stream it would read beyond it.
inline __m128 load3(const float* p, bool last) {
  if (!last) return _mm_loadu_ps(p);
  return _mm_movelh_ps(_mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(p))), _mm_load_ss(p + 2));
}

template <int K>
inline __m128 blendColumn(const float* const* matrix, const __m128* w, int column) {
  __m128 c = _mm_mul_ps(w[0], _mm_load_ps(matrix[0] + 4 * column));
  for (int k = 1; k < K; ++k) c = _mm_add_ps(c, _mm_mul_ps(w[k], _mm_load_ps(matrix[k] + 4 * column)));
  return c;
}

template <int K, bool Normals>
void skinBatch(const SkinWeights::Batch& batch, const Streams& s) {
  const std::size_t first = s.first, n = s.end(batch);
  const float* __restrict palette = s.palette;
  const float* positions = &s.positions->x;
  const float* normals = Normals ? &s.normals->x : nullptr;
  float* outPositions = &s.outPositions->x;
  float* outNormals = Normals ? &s.outNormals->x : nullptr;
  const std::uint32_t* __restrict vertices = batch.vertices.data();
  const std::uint16_t* __restrict joints = batch.joints.data() + first * K;
  const float* __restrict weights = batch.weights.data() + first * K;
  const std::size_t end = 3 * s.vertexCount;  // floats in each stream
  for (std::size_t i = first; i < n; ++i, joints += K, weights += K) {
    const std::size_t v = 3 * std::size_t(vertices[i]);
    __m128 w[K];
    if constexpr (K == 4) {
      const __m128 all = _mm_loadu_ps(weights);
      w[0] = splat<0>(all), w[1] = splat<1>(all), w[2] = splat<2>(all), w[3] = splat<3>(all);
    } else {
      for (int k = 0; k < K; ++k) w[k] = _mm_set1_ps(weights[k]);
    }
    const float* matrix[K];
    for (int k = 0; k < K; ++k) matrix[k] = palette + 16 * std::size_t(joints[k]);
    const __m128 c0 = blendColumn<K>(matrix, w, 0), c1 = blendColumn<K>(matrix, w, 1);
    const __m128 c2 = blendColumn<K>(matrix, w, 2), c3 = blendColumn<K>(matrix, w, 3);
    const bool last = v + 3 == end;
    const __m128 p = load3(positions + v, last);
    const __m128 out =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, splat<0>(p)), _mm_mul_ps(c1, splat<1>(p))), _mm_add_ps(_mm_mul_ps(c2, splat<2>(p)), c3));
    store3(outPositions + v, out);
    if constexpr (Normals) {
      const __m128 q = load3(normals + v, last);
      const __m128 normal = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, splat<0>(q)), _mm_mul_ps(c1, splat<1>(q))), _mm_mul_ps(c2, splat<2>(q)));
      store3(outNormals + v, normal);
    }
  }
}

template <bool Normals>
void dispatch(const SkinWeights::Batch& batch, int influences, const Streams& s) {
  switch (influences) {
    case 1: skinBatch<1, Normals>(batch, s); break;
    case 2: skinBatch<2, Normals>(batch, s); break;
    case 3: skinBatch<3, Normals>(batch, s); break;
    default: skinBatch<4, Normals>(batch, s); break;
  }
}

}  // namespace

void skinSse2(const SkinWeights::Batch& batch, int influences, const Streams& s) {
  if (s.normals) dispatch<true>(batch, influences, s);
  else dispatch<false>(batch, influences, s);
}

}  // namespace avatara::body::kernels
