// Linear blend skinning with AVX2 + FMA (this file alone is compiled with -mavx2 -mfma; it runs
// only where bestSimdPath() found both). Two matrix columns blend per 256-bit register, and
// fused multiply-adds halve the blending work of the SSE2 path.
#include <immintrin.h>

#include "runtime/body/skinning_kernels.h"

namespace avatara::body::kernels {

namespace {

inline void store3(glm::vec3& out, __m128 v) {
  _mm_storel_pi(reinterpret_cast<__m64*>(&out.x), v);
  _mm_store_ss(&out.z, _mm_movehl_ps(v, v));
}

template <int K, bool Normals>
void skinBatch(const SkinWeights::Batch& batch, const Streams& s) {
  const std::size_t n = batch.vertices.size();
  const std::uint16_t* joints = batch.joints.data();
  const float* weights = batch.weights.data();
  for (std::size_t i = 0; i < n; ++i, joints += K, weights += K) {
    const std::uint32_t v = batch.vertices[i];
    const float* m = &s.matrices[joints[0]][0][0];
    __m256 w = _mm256_set1_ps(weights[0]);
    __m256 c01 = _mm256_mul_ps(w, _mm256_loadu_ps(m));
    __m256 c23 = _mm256_mul_ps(w, _mm256_loadu_ps(m + 8));
    for (int k = 1; k < K; ++k) {
      m = &s.matrices[joints[k]][0][0];
      w = _mm256_set1_ps(weights[k]);
      c01 = _mm256_fmadd_ps(w, _mm256_loadu_ps(m), c01);
      c23 = _mm256_fmadd_ps(w, _mm256_loadu_ps(m + 8), c23);
    }
    const __m128 c0 = _mm256_castps256_ps128(c01), c1 = _mm256_extractf128_ps(c01, 1);
    const __m128 c2 = _mm256_castps256_ps128(c23), c3 = _mm256_extractf128_ps(c23, 1);
    const glm::vec3& p = s.positions[v];
    const __m128 out =
        _mm_fmadd_ps(c0, _mm_set1_ps(p.x), _mm_fmadd_ps(c1, _mm_set1_ps(p.y), _mm_fmadd_ps(c2, _mm_set1_ps(p.z), c3)));
    store3(s.outPositions[v], out);
    if constexpr (Normals) {
      const glm::vec3& q = s.normals[v];
      const __m128 normal =
          _mm_fmadd_ps(c0, _mm_set1_ps(q.x), _mm_fmadd_ps(c1, _mm_set1_ps(q.y), _mm_mul_ps(c2, _mm_set1_ps(q.z))));
      store3(s.outNormals[v], normal);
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

void skinAvx2(const SkinWeights::Batch& batch, int influences, const Streams& s) {
  if (s.normals) dispatch<true>(batch, influences, s);
  else dispatch<false>(batch, influences, s);
}

}  // namespace avatara::body::kernels
