// Linear blend skinning with SSE2, the x86-64 baseline: blend the four columns of the joint
// matrices by weight, then transform the position (and normal) once.
//
// Written for the instruction count, since the loop is bound by it rather than by memory: the
// palette is the job's 64-byte-aligned copy, so each column's load folds into its multiply; a
// vertex's four weights are one load and four shuffles; the streams are plain pointers
// (BatchStreams), so no store makes the compiler reload one from the job.
#include <emmintrin.h>

#include "runtime/body/skinning_simd.h"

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
  const BatchStreams<K, Normals> b(batch, s);
  const std::size_t end = 3 * s.vertexCount;  // floats in each stream
  b.forEach([&](std::size_t v, const std::uint16_t* joints, const float* weights) {
    __m128 w[K];
    if constexpr (K == 4) {
      const __m128 all = _mm_loadu_ps(weights);
      w[0] = splat<0>(all), w[1] = splat<1>(all), w[2] = splat<2>(all), w[3] = splat<3>(all);
    } else {
      for (int k = 0; k < K; ++k) w[k] = _mm_set1_ps(weights[k]);
    }
    const float* matrix[K];
    for (int k = 0; k < K; ++k) matrix[k] = b.palette + 16 * std::size_t(joints[k]);
    const __m128 c0 = blendColumn<K>(matrix, w, 0), c1 = blendColumn<K>(matrix, w, 1);
    const __m128 c2 = blendColumn<K>(matrix, w, 2), c3 = blendColumn<K>(matrix, w, 3);
    const bool last = v + 3 == end;
    const __m128 p = load3(b.positions + v, last);
    const __m128 out =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, splat<0>(p)), _mm_mul_ps(c1, splat<1>(p))), _mm_add_ps(_mm_mul_ps(c2, splat<2>(p)), c3));
    store3(b.outPositions + v, out);
    if constexpr (Normals) {
      const __m128 q = load3(b.normals + v, last);
      const __m128 normal = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, splat<0>(q)), _mm_mul_ps(c1, splat<1>(q))), _mm_mul_ps(c2, splat<2>(q)));
      store3(b.outNormals + v, normal);
    }
  });
}

}  // namespace

void skinSse2(const SkinWeights::Batch& batch, int influences, const Streams& s) {
  specialised(influences, s.normals != nullptr, [&]<int K, bool Normals>() { skinBatch<K, Normals>(batch, s); });
}

}  // namespace avatara::body::kernels
