#include "runtime/body/skinning.h"

#include <algorithm>
#include <cstring>
#include <thread>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "runtime/body/skinning_kernels.h"

namespace avatara::body {

namespace kernels {

void skinScalar(const SkinWeights::Batch& batch, int k, const Streams& s) {
  for (std::size_t i = s.first, end = s.end(batch); i < end; ++i) {
    const std::uint32_t v = batch.vertices[i];
    glm::mat4 blended(0.0f);
    for (int n = 0; n < k; ++n)
      blended += batch.weights[i * std::size_t(k) + std::size_t(n)] * s.matrices[batch.joints[i * std::size_t(k) + std::size_t(n)]];
    s.outPositions[v] = glm::vec3(blended * glm::vec4(s.positions[v], 1.0f));
    if (s.normals) s.outNormals[v] = glm::mat3(blended) * s.normals[v];
  }
}

// The scalar dual-quaternion path (also the AVX2 path's last few vertices of a batch).
void skinDualQuaternionScalar(const SkinWeights::Batch& batch, int k, const float* joints, const Streams& s) {
  const auto real = [&](std::size_t j) { return glm::quat(joints[8 * j + 3], joints[8 * j], joints[8 * j + 1], joints[8 * j + 2]); };
  const auto dual = [&](std::size_t j) { return glm::quat(joints[8 * j + 7], joints[8 * j + 4], joints[8 * j + 5], joints[8 * j + 6]); };
  for (std::size_t i = s.first, end = s.end(batch); i < end; ++i) {
    const std::uint32_t v = batch.vertices[i];
    const glm::quat first = real(batch.joints[i * std::size_t(k)]);
    glm::quat r(0, 0, 0, 0), d(0, 0, 0, 0);
    for (int n = 0; n < k; ++n) {
      const std::size_t j = batch.joints[i * std::size_t(k) + std::size_t(n)];
      float w = batch.weights[i * std::size_t(k) + std::size_t(n)];
      // Hemisphere alignment: q and −q are one rotation; blend them on the same side.
      if (glm::dot(first, real(j)) < 0.0f) w = -w;
      r += w * real(j);
      d += w * dual(j);
    }
    const float length = glm::length(r);
    r /= length;
    d /= length;
    const glm::vec3 rv(r.x, r.y, r.z), dv(d.x, d.y, d.z);
    const glm::vec3 translation = 2.0f * (r.w * dv - d.w * rv + glm::cross(rv, dv));
    s.outPositions[v] = r * s.positions[v] + translation;
    if (s.normals) s.outNormals[v] = r * s.normals[v];
  }
}

}  // namespace kernels

namespace {

// A rigid matrix as a unit dual quaternion: rotation q, translation t → (q, ½·t·q), as the
// kernels take it (eight floats).
void toDualQuaternion(const glm::mat4& m, float* out) {
  const glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(m)));
  const glm::vec3 t(m[3]);
  const glm::quat d = 0.5f * (glm::quat(0.0f, t.x, t.y, t.z) * q);
  const float values[8] = {q.x, q.y, q.z, q.w, d.x, d.y, d.z, d.w};
  std::copy(std::begin(values), std::end(values), out);
}

// One share of every batch, [share/shares, (share+1)/shares) of its entries.
void skinShare(const SkinningJob& job, SkinningMethod method, SimdPath path, const float* palette, const float* dualQuaternions,
               const kernels::Opposites& opposites, std::size_t share, std::size_t shares) {
  kernels::Streams streams{job.matrices.data(), palette, job.positions.data(), job.normals.empty() ? nullptr : job.normals.data(),
                           job.outPositions.data(), job.outNormals.empty() ? nullptr : job.outNormals.data(), job.positions.size()};
  for (int k = 1; k <= kMaxInfluences; ++k) {
    const SkinWeights::Batch& batch = job.weights->batches[std::size_t(k - 1)];
    if (batch.vertices.empty()) continue;
    // Share boundaries on multiples of eight: the AVX2 dual-quaternion path skins eight entries
    // at a time and the last few alone, so every share must group them as one thread does.
    const auto boundary = [&](std::size_t s) { return s == shares ? batch.vertices.size() : batch.vertices.size() * s / shares / 8 * 8; };
    streams.first = boundary(share);
    streams.last = boundary(share + 1);
    if (method == SkinningMethod::DualQuaternion) {
      if (path == SimdPath::Avx2 || path == SimdPath::Avx512) kernels::skinDualQuaternionAvx2(batch, k, dualQuaternions, opposites, streams);
      else kernels::skinDualQuaternionScalar(batch, k, dualQuaternions, streams);
      continue;
    }
    switch (path) {
      case SimdPath::Scalar: kernels::skinScalar(batch, k, streams); break;
      case SimdPath::Sse2: kernels::skinSse2(batch, k, streams); break;
      case SimdPath::Avx2: kernels::skinAvx2(batch, k, streams); break;
      case SimdPath::Avx512: kernels::skinAvx512(batch, k, streams); break;
    }
  }
}

// Whether a table of the joint pairs pays for itself in one job: J² dot products against one
// per influence after a vertex's first.
bool tablePays(const SkinningJob& job) { return job.matrices.size() * job.matrices.size() <= hemisphereTests(*job.weights); }

}  // namespace

std::size_t hemisphereTests(const SkinWeights& weights) {
  std::size_t tests = 0;
  for (int k = 2; k <= kMaxInfluences; ++k) tests += weights.batches[std::size_t(k - 1)].vertices.size() * std::size_t(k - 1);
  return tests;
}

void SkinningPalette::prepare(std::span<const glm::mat4> matrices, bool dualQuaternions, bool opposites) {
  joints_ = matrices.size();
  aligned_.resize(joints_);
  std::memcpy(static_cast<void*>(aligned_.data()), matrices.data(), matrices.size_bytes());
  dual_.clear();
  opposite_.clear();
  if (!dualQuaternions) return;
  dual_.resize(8 * joints_);
  for (std::size_t j = 0; j < joints_; ++j) toDualQuaternion(matrices[j], &dual_[8 * j]);
  if (!opposites || joints_ > kMaxTableJoints) return;
  // By the scalar path's own test, so that both paths choose the same sides.
  const auto real = [&](std::size_t j) {
    const float* q = &dual_[8 * j];
    return glm::quat(q[3], q[0], q[1], q[2]);
  };
  opposite_.resize(joints_ * joints_);
  for (std::size_t a = 0; a < joints_; ++a)
    for (std::size_t b = 0; b < joints_; ++b) opposite_[a * joints_ + b] = glm::dot(real(a), real(b)) < 0.0f ? 1 : 0;
}

SimdPath bestSimdPath() {
  static const SimdPath best = [] {
    __builtin_cpu_init();
    const bool fma = __builtin_cpu_supports("fma");
    if (fma && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq"))
      return SimdPath::Avx512;
    if (fma && __builtin_cpu_supports("avx2")) return SimdPath::Avx2;
    return SimdPath::Sse2;
  }();
  return best;
}

const char* toString(SimdPath path) {
  switch (path) {
    case SimdPath::Scalar: return "scalar";
    case SimdPath::Sse2: return "SSE2";
    case SimdPath::Avx2: return "AVX2+FMA";
    case SimdPath::Avx512: return "AVX-512";
  }
  return "scalar";
}

bool SkinningJob::validate() const {
  if (!weights || weights->vertexCount != positions.size() || outPositions.size() != positions.size()) return false;
  if (!normals.empty() && (normals.size() != positions.size() || outNormals.size() != normals.size())) return false;
  if (normals.empty() && !outNormals.empty()) return false;
  return !matrices.empty() && weights->maxJoint < matrices.size();
}

bool SkinningJob::run(SkinningMethod method, SimdPath path, std::size_t threads) const {
  if (!validate()) return false;
  // Paths are ordered by what they need; one this CPU lacks falls back to its best.
  if (path > bestSimdPath()) path = bestSimdPath();
  // The palette, prepared once for every share. A job's own is kept per thread between calls:
  // a player skinning every frame allocates nothing.
  const bool dual = method == SkinningMethod::DualQuaternion;
  const SkinningPalette* prepared = palette;
  if (!prepared || prepared->size() != matrices.size() || (dual && !prepared->hasDualQuaternions())) {
    thread_local SkinningPalette own;
    own.prepare(matrices, dual, dual && path >= SimdPath::Avx2 && tablePays(*this));
    prepared = &own;
  }
  const float* aligned = prepared->aligned();
  const float* table = prepared->dualQuaternions();
  kernels::Opposites opposites;
  if (path >= SimdPath::Avx2 && prepared->opposites()) opposites = {prepared->opposites(), prepared->size()};
  if (threads == 0)
    threads = positions.size() >= kParallelSkinningVertices ? std::max(1u, std::thread::hardware_concurrency()) : 1;
  // The shares write disjoint vertices (each is in one batch entry): no locks. (The palette is
  // passed by pointers: inside a helper, the thread_local's name would mean the helper's own.)
  std::vector<std::jthread> helpers;
  for (std::size_t share = 1; share < threads; ++share)
    helpers.emplace_back([this, method, path, aligned, table, opposites, share, threads] {
      skinShare(*this, method, path, aligned, table, opposites, share, threads);
    });
  skinShare(*this, method, path, aligned, table, opposites, 0, threads);
  return true;
}

}  // namespace avatara::body
