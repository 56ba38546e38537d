// Linear blend skinning with SSE2, the x86-64 baseline: blend the four columns of the joint
// matrices by weight, then transform the position (and normal) once.
#include <emmintrin.h>

#include "runtime/body/skinning_kernels.h"

namespace avatara::body::kernels {

namespace {

inline void store3(glm::vec3& out, __m128 v) {
  _mm_storel_pi(reinterpret_cast<__m64*>(&out.x), v);
  _mm_store_ss(&out.z, _mm_movehl_ps(v, v));
}

template <int K, bool Normals>
void skinBatch(const SkinWeights::Batch& batch, const Streams& s) {
  const std::size_t n = s.end(batch);
  const std::uint16_t* joints = batch.joints.data() + s.first * K;
  const float* weights = batch.weights.data() + s.first * K;
  for (std::size_t i = s.first; i < n; ++i, joints += K, weights += K) {
    const std::uint32_t v = batch.vertices[i];
    const float* m = &s.matrices[joints[0]][0][0];
    __m128 w = _mm_set1_ps(weights[0]);
    __m128 c0 = _mm_mul_ps(w, _mm_loadu_ps(m));
    __m128 c1 = _mm_mul_ps(w, _mm_loadu_ps(m + 4));
    __m128 c2 = _mm_mul_ps(w, _mm_loadu_ps(m + 8));
    __m128 c3 = _mm_mul_ps(w, _mm_loadu_ps(m + 12));
    for (int k = 1; k < K; ++k) {
      m = &s.matrices[joints[k]][0][0];
      w = _mm_set1_ps(weights[k]);
      c0 = _mm_add_ps(c0, _mm_mul_ps(w, _mm_loadu_ps(m)));
      c1 = _mm_add_ps(c1, _mm_mul_ps(w, _mm_loadu_ps(m + 4)));
      c2 = _mm_add_ps(c2, _mm_mul_ps(w, _mm_loadu_ps(m + 8)));
      c3 = _mm_add_ps(c3, _mm_mul_ps(w, _mm_loadu_ps(m + 12)));
    }
    const glm::vec3& p = s.positions[v];
    const __m128 out = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, _mm_set1_ps(p.x)), _mm_mul_ps(c1, _mm_set1_ps(p.y))),
                                  _mm_add_ps(_mm_mul_ps(c2, _mm_set1_ps(p.z)), c3));
    store3(s.outPositions[v], out);
    if constexpr (Normals) {
      const glm::vec3& q = s.normals[v];
      const __m128 normal = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, _mm_set1_ps(q.x)), _mm_mul_ps(c1, _mm_set1_ps(q.y))),
                                       _mm_mul_ps(c2, _mm_set1_ps(q.z)));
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

void skinSse2(const SkinWeights::Batch& batch, int influences, const Streams& s) {
  if (s.normals) dispatch<true>(batch, influences, s);
  else dispatch<false>(batch, influences, s);
}

}  // namespace avatara::body::kernels
