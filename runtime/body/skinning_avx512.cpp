// Linear blend skinning with AVX-512 (this file alone is compiled with -mavx512f -mavx512vl
// -mfma; it runs only where bestSimdPath() found them). A whole 4×4 matrix fits one 512-bit
// register, so each influence is one load and one fused multiply-add; the point is spread
// across the four columns' lanes by one permute and the columns summed by two folds.
// GCC 12's AVX-512 headers fill the lanes an intrinsic leaves alone with `_mm*_undefined_*()`,
// which -Wmaybe-uninitialized then reports at every use (GCC bug 105593).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <cstdint>

#include "runtime/body/skinning_simd.h"

namespace avatara::body::kernels {

namespace {

// c0·x + c1·y + c2·z + c3·w for the blended matrix's columns c0..c3 (lanes 0-3, 4-7, 8-11,
// 12-15) and the point (x, y, z, w) in the low lanes of `point`.
inline __m128 transform(__m512 matrix, __m128 point) {
  const __m512i spread = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
  const __m512 products = _mm512_mul_ps(matrix, _mm512_permutexvar_ps(spread, _mm512_zextps128_ps512(point)));
  const __m256 halves = _mm256_add_ps(_mm512_castps512_ps256(products), _mm512_extractf32x8_ps(products, 1));
  return _mm_add_ps(_mm256_castps256_ps128(halves), _mm256_extractf128_ps(halves, 1));
}

template <int K, bool Normals>
void skinBatch(const SkinWeights::Batch& batch, const Streams& s) {
  const BatchStreams<K, Normals> b(batch, s);
  const __m128 one = _mm_set1_ps(1.0f);
  b.forEach([&](std::size_t v, const std::uint16_t* joints, const float* weights) {
    __m512 blended = _mm512_mul_ps(_mm512_set1_ps(weights[0]), _mm512_load_ps(b.palette + 16 * std::size_t(joints[0])));
    for (int k = 1; k < K; ++k)
      blended = _mm512_fmadd_ps(_mm512_set1_ps(weights[k]), _mm512_load_ps(b.palette + 16 * std::size_t(joints[k])), blended);
    // Masked loads and stores touch the three floats alone, never the next point's.
    const __m128 point = _mm_mask_loadu_ps(one, 0x7, b.positions + v);  // (x, y, z, 1)
    _mm_mask_storeu_ps(b.outPositions + v, 0x7, transform(blended, point));
    if constexpr (Normals) _mm_mask_storeu_ps(b.outNormals + v, 0x7, transform(blended, _mm_maskz_loadu_ps(0x7, b.normals + v)));
  });
}

}  // namespace

void skinAvx512(const SkinWeights::Batch& batch, int influences, const Streams& s) {
  specialised(influences, s.normals != nullptr, [&]<int K, bool Normals>() { skinBatch<K, Normals>(batch, s); });
}

}  // namespace avatara::body::kernels
