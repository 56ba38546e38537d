// Linear blend skinning with AVX2 + FMA (this file alone is compiled with -mavx2 -mfma; it runs
// only where bestSimdPath() found both). Two matrix columns blend per 256-bit register, and
// fused multiply-adds halve the blending work of the SSE2 path.
#include <immintrin.h>

#include <cstdint>

#include "runtime/body/skinning_simd.h"

namespace avatara::body::kernels {

namespace {

inline void store3(float* out, __m128 v) {
  _mm_storel_pi(reinterpret_cast<__m64*>(out), v);
  _mm_store_ss(out + 2, _mm_movehl_ps(v, v));
}

// As the SSE2 path: the streams as plain pointers, each influence's matrix addressed once, its two halves' loads folded into the fused
// multiply-adds, the point's components broadcast straight from memory.
template <int K, bool Normals>
void skinBatch(const SkinWeights::Batch& batch, const Streams& s) {
  const BatchStreams<K, Normals> b(batch, s);
  b.forEach([&](std::size_t v, const std::uint16_t* joints, const float* weights) {
    const float* m = b.palette + 16 * std::size_t(joints[0]);
    __m256 w = _mm256_broadcast_ss(weights);
    __m256 c01 = _mm256_mul_ps(w, _mm256_load_ps(m));
    __m256 c23 = _mm256_mul_ps(w, _mm256_load_ps(m + 8));
    for (int k = 1; k < K; ++k) {
      m = b.palette + 16 * std::size_t(joints[k]);
      w = _mm256_broadcast_ss(weights + k);
      c01 = _mm256_fmadd_ps(w, _mm256_load_ps(m), c01);
      c23 = _mm256_fmadd_ps(w, _mm256_load_ps(m + 8), c23);
    }
    const __m128 c0 = _mm256_castps256_ps128(c01), c1 = _mm256_extractf128_ps(c01, 1);
    const __m128 c2 = _mm256_castps256_ps128(c23), c3 = _mm256_extractf128_ps(c23, 1);
    const float* p = b.positions + v;
    const __m128 out = _mm_fmadd_ps(c0, _mm_broadcast_ss(p), _mm_fmadd_ps(c1, _mm_broadcast_ss(p + 1), _mm_fmadd_ps(c2, _mm_broadcast_ss(p + 2), c3)));
    store3(b.outPositions + v, out);
    if constexpr (Normals) {
      const float* q = b.normals + v;
      const __m128 normal = _mm_fmadd_ps(c0, _mm_broadcast_ss(q), _mm_fmadd_ps(c1, _mm_broadcast_ss(q + 1), _mm_mul_ps(c2, _mm_broadcast_ss(q + 2))));
      store3(b.outNormals + v, normal);
    }
  });
}

}  // namespace

void skinAvx2(const SkinWeights::Batch& batch, int influences, const Streams& s) {
  specialised(influences, s.normals != nullptr, [&]<int K, bool Normals>() { skinBatch<K, Normals>(batch, s); });
}

}  // namespace avatara::body::kernels

// Dual-quaternion skinning, eight vertices at a time: each vertex's blend is one register (a
// dual quaternion is eight floats), the eight blends are transposed into lanes, and the
// normalisation and the rigid transform are the scalar path's arithmetic lane by lane. Where
// the eight vertices are consecutive they are loaded and stored as three registers each.
namespace avatara::body::kernels {

namespace {

struct Lanes3 {
  __m256 x, y, z;
};

inline Lanes3 cross(const Lanes3& a, const Lanes3& b) {
  return {_mm256_fmsub_ps(a.y, b.z, _mm256_mul_ps(a.z, b.y)), _mm256_fmsub_ps(a.z, b.x, _mm256_mul_ps(a.x, b.z)),
          _mm256_fmsub_ps(a.x, b.y, _mm256_mul_ps(a.y, b.x))};
}

// v + 2·(w·(u × v) + u × (u × v)) for the unit quaternion (u, w): glm's quat * vec3.
inline Lanes3 rotate(const Lanes3& u, __m256 w, const Lanes3& v) {
  const Lanes3 uv = cross(u, v), uuv = cross(u, uv);
  const __m256 two = _mm256_set1_ps(2.0f);
  return {_mm256_fmadd_ps(two, _mm256_fmadd_ps(uv.x, w, uuv.x), v.x), _mm256_fmadd_ps(two, _mm256_fmadd_ps(uv.y, w, uuv.y), v.y),
          _mm256_fmadd_ps(two, _mm256_fmadd_ps(uv.z, w, uuv.z), v.z)};
}

inline Lanes3 gather3(const glm::vec3* points, const std::uint32_t* v) {
  const glm::vec3 &a = points[v[0]], &b = points[v[1]], &c = points[v[2]], &d = points[v[3]];
  const glm::vec3 &e = points[v[4]], &f = points[v[5]], &g = points[v[6]], &h = points[v[7]];
  return {_mm256_setr_ps(a.x, b.x, c.x, d.x, e.x, f.x, g.x, h.x), _mm256_setr_ps(a.y, b.y, c.y, d.y, e.y, f.y, g.y, h.y),
          _mm256_setr_ps(a.z, b.z, c.z, d.z, e.z, f.z, g.z, h.z)};
}

inline void scatter3(glm::vec3* points, const std::uint32_t* vertices, const Lanes3& p) {
  alignas(32) float x[8], y[8], z[8];
  _mm256_store_ps(x, p.x), _mm256_store_ps(y, p.y), _mm256_store_ps(z, p.z);
  for (int l = 0; l < 8; ++l) points[vertices[l]] = glm::vec3(x[l], y[l], z[l]);
}

// Eight consecutive points (24 floats) into lanes and back: three loads or stores and a few
// shuffles instead of 24 single floats (the shuffle pattern of Intel's "3D vector
// normalization using 256-bit Intel AVX").
inline Lanes3 load3(const glm::vec3* points) {
  const float* p = &points->x;
  __m256 m03 = _mm256_castps128_ps256(_mm_loadu_ps(p));  // x0 y0 z0 x1
  __m256 m14 = _mm256_castps128_ps256(_mm_loadu_ps(p + 4));
  __m256 m25 = _mm256_castps128_ps256(_mm_loadu_ps(p + 8));
  m03 = _mm256_insertf128_ps(m03, _mm_loadu_ps(p + 12), 1);
  m14 = _mm256_insertf128_ps(m14, _mm_loadu_ps(p + 16), 1);
  m25 = _mm256_insertf128_ps(m25, _mm_loadu_ps(p + 20), 1);
  const __m256 xy = _mm256_shuffle_ps(m14, m25, _MM_SHUFFLE(2, 1, 3, 2));
  const __m256 yz = _mm256_shuffle_ps(m03, m14, _MM_SHUFFLE(1, 0, 2, 1));
  return {_mm256_shuffle_ps(m03, xy, _MM_SHUFFLE(2, 0, 3, 0)), _mm256_shuffle_ps(yz, xy, _MM_SHUFFLE(3, 1, 2, 0)),
          _mm256_shuffle_ps(yz, m25, _MM_SHUFFLE(3, 0, 3, 1))};
}

inline void store3(glm::vec3* points, const Lanes3& v) {
  float* p = &points->x;
  const __m256 xy = _mm256_shuffle_ps(v.x, v.y, _MM_SHUFFLE(2, 0, 2, 0));
  const __m256 yz = _mm256_shuffle_ps(v.y, v.z, _MM_SHUFFLE(3, 1, 3, 1));
  const __m256 zx = _mm256_shuffle_ps(v.z, v.x, _MM_SHUFFLE(3, 1, 2, 0));
  const __m256 r03 = _mm256_shuffle_ps(xy, zx, _MM_SHUFFLE(2, 0, 2, 0));
  const __m256 r14 = _mm256_shuffle_ps(yz, xy, _MM_SHUFFLE(3, 1, 2, 0));
  const __m256 r25 = _mm256_shuffle_ps(zx, yz, _MM_SHUFFLE(3, 1, 3, 1));
  _mm256_storeu_ps(p, _mm256_permute2f128_ps(r03, r14, 0x20));
  _mm256_storeu_ps(p + 8, _mm256_permute2f128_ps(r25, r03, 0x30));
  _mm256_storeu_ps(p + 16, _mm256_permute2f128_ps(r14, r25, 0x31));
}

// Eight registers of eight floats turned so that register c holds float c of each.
inline void transpose8(__m256 m[8]) {
  const __m256 t0 = _mm256_unpacklo_ps(m[0], m[1]), t1 = _mm256_unpackhi_ps(m[0], m[1]);
  const __m256 t2 = _mm256_unpacklo_ps(m[2], m[3]), t3 = _mm256_unpackhi_ps(m[2], m[3]);
  const __m256 t4 = _mm256_unpacklo_ps(m[4], m[5]), t5 = _mm256_unpackhi_ps(m[4], m[5]);
  const __m256 t6 = _mm256_unpacklo_ps(m[6], m[7]), t7 = _mm256_unpackhi_ps(m[6], m[7]);
  const __m256 u0 = _mm256_shuffle_ps(t0, t2, 0x44), u1 = _mm256_shuffle_ps(t0, t2, 0xEE);
  const __m256 u2 = _mm256_shuffle_ps(t1, t3, 0x44), u3 = _mm256_shuffle_ps(t1, t3, 0xEE);
  const __m256 u4 = _mm256_shuffle_ps(t4, t6, 0x44), u5 = _mm256_shuffle_ps(t4, t6, 0xEE);
  const __m256 u6 = _mm256_shuffle_ps(t5, t7, 0x44), u7 = _mm256_shuffle_ps(t5, t7, 0xEE);
  m[0] = _mm256_permute2f128_ps(u0, u4, 0x20), m[1] = _mm256_permute2f128_ps(u1, u5, 0x20);
  m[2] = _mm256_permute2f128_ps(u2, u6, 0x20), m[3] = _mm256_permute2f128_ps(u3, u7, 0x20);
  m[4] = _mm256_permute2f128_ps(u0, u4, 0x31), m[5] = _mm256_permute2f128_ps(u1, u5, 0x31);
  m[6] = _mm256_permute2f128_ps(u2, u6, 0x31), m[7] = _mm256_permute2f128_ps(u3, u7, 0x31);
}

template <int K, bool Normals, bool Table>
void skinDualBatch(const SkinWeights::Batch& batch, const float* joints, const Opposites& table, const Streams& s) {
  [[maybe_unused]] const std::uint8_t* opposite = table.pairs;
  [[maybe_unused]] const std::size_t jointCount = table.joints;
  const std::size_t end = s.end(batch);
  const std::size_t whole = end > s.first ? s.first + (end - s.first) / 8 * 8 : s.first;
  const std::uint16_t* influence = batch.joints.data() + s.first * K;
  const float* weight = batch.weights.data() + s.first * K;
  for (std::size_t i = s.first; i < whole; i += 8) {
    // Each vertex's blend as one register (its dual quaternion's eight floats), as the linear
    // path blends matrices: one load and one fused multiply-add per influence.
    __m256 blend[8];
    for (int l = 0; l < 8; ++l, influence += K, weight += K) {
      const __m256 first = _mm256_loadu_ps(joints + 8 * influence[0]);
      __m256 sum = _mm256_mul_ps(_mm256_set1_ps(weight[0]), first);
      for (int n = 1; n < K; ++n) {
        const __m256 q = _mm256_loadu_ps(joints + 8 * influence[n]);
        // Hemisphere alignment: a rotation opposite the first's blends negated, without a
        // branch (the signs of a pose's joints are as good as random to a predictor): from the
        // frame's table of joint pairs where there is one, else from the dot product here.
        __m256 w;
        if constexpr (Table) {
          const std::uint32_t sign = std::uint32_t(opposite[std::size_t(influence[0]) * jointCount + influence[n]]) << 31;
          w = _mm256_castsi256_ps(_mm256_xor_si256(_mm256_castps_si256(_mm256_set1_ps(weight[n])), _mm256_set1_epi32(int(sign))));
        } else {
          const __m128 products = _mm_mul_ps(_mm256_castps256_ps128(first), _mm256_castps256_ps128(q));
          const __m128 pairs = _mm_add_ps(products, _mm_shuffle_ps(products, products, _MM_SHUFFLE(2, 3, 0, 1)));
          const __m128 dot = _mm_add_ps(pairs, _mm_shuffle_ps(pairs, pairs, _MM_SHUFFLE(1, 0, 3, 2)));  // in every lane
          const __m128 flip = _mm_and_ps(_mm_cmplt_ps(dot, _mm_setzero_ps()), _mm_set1_ps(-0.0f));
          w = _mm256_xor_ps(_mm256_set1_ps(weight[n]), _mm256_set_m128(flip, flip));
        }
        sum = _mm256_fmadd_ps(w, q, sum);
      }
      blend[l] = sum;
    }
    transpose8(blend);
    __m256 r[4] = {blend[0], blend[1], blend[2], blend[3]}, d[4] = {blend[4], blend[5], blend[6], blend[7]};
    const __m256 length = _mm256_sqrt_ps(_mm256_fmadd_ps(r[0], r[0], _mm256_fmadd_ps(r[1], r[1],
                                           _mm256_fmadd_ps(r[2], r[2], _mm256_mul_ps(r[3], r[3])))));
    const __m256 inverse = _mm256_div_ps(_mm256_set1_ps(1.0f), length);
    for (int c = 0; c < 4; ++c) r[c] = _mm256_mul_ps(r[c], inverse), d[c] = _mm256_mul_ps(d[c], inverse);
    const Lanes3 rv{r[0], r[1], r[2]}, dv{d[0], d[1], d[2]};
    // t = 2·(w_r·d − w_d·r + r × d)
    const Lanes3 rd = cross(rv, dv);
    const __m256 two = _mm256_set1_ps(2.0f);
    const Lanes3 t{_mm256_mul_ps(two, _mm256_add_ps(_mm256_fnmadd_ps(d[3], rv.x, _mm256_mul_ps(r[3], dv.x)), rd.x)),
                   _mm256_mul_ps(two, _mm256_add_ps(_mm256_fnmadd_ps(d[3], rv.y, _mm256_mul_ps(r[3], dv.y)), rd.y)),
                   _mm256_mul_ps(two, _mm256_add_ps(_mm256_fnmadd_ps(d[3], rv.z, _mm256_mul_ps(r[3], dv.z)), rd.z))};
    const std::uint32_t* vertices = batch.vertices.data() + i;
    // A batch lists its vertices in ascending order, so eight that span eight indices are
    // consecutive: most of a batch where a mesh's neighbours share their influence count.
    if (vertices[7] - vertices[0] == 7) {
      const std::uint32_t v = vertices[0];
      const Lanes3 p = rotate(rv, r[3], load3(s.positions + v));
      store3(s.outPositions + v, {_mm256_add_ps(p.x, t.x), _mm256_add_ps(p.y, t.y), _mm256_add_ps(p.z, t.z)});
      if constexpr (Normals) store3(s.outNormals + v, rotate(rv, r[3], load3(s.normals + v)));
    } else {
      const Lanes3 p = rotate(rv, r[3], gather3(s.positions, vertices));
      scatter3(s.outPositions, vertices, {_mm256_add_ps(p.x, t.x), _mm256_add_ps(p.y, t.y), _mm256_add_ps(p.z, t.z)});
      if constexpr (Normals) scatter3(s.outNormals, vertices, rotate(rv, r[3], gather3(s.normals, vertices)));
    }
  }
  Streams rest = s;  // the last entries, fewer than eight
  rest.first = whole;
  skinDualQuaternionScalar(batch, K, joints, rest);
}

}  // namespace

void skinDualQuaternionAvx2(const SkinWeights::Batch& batch, int influences, const float* joints, const Opposites& table,
                            const Streams& s) {
  const bool normals = s.normals != nullptr;
  if (table.pairs)
    specialised(influences, normals, [&]<int K, bool Normals>() { skinDualBatch<K, Normals, true>(batch, joints, table, s); });
  else
    specialised(influences, normals, [&]<int K, bool Normals>() { skinDualBatch<K, Normals, false>(batch, joints, table, s); });
}

}  // namespace avatara::body::kernels
