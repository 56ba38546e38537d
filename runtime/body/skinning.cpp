#include "runtime/body/skinning.h"

#include <glm/gtc/quaternion.hpp>

#include "runtime/body/skinning_kernels.h"

namespace avatara::body {

namespace kernels {

void skinScalar(const SkinWeights::Batch& batch, int k, const Streams& s) {
  for (std::size_t i = 0; i < batch.vertices.size(); ++i) {
    const std::uint32_t v = batch.vertices[i];
    glm::mat4 blended(0.0f);
    for (int n = 0; n < k; ++n)
      blended += batch.weights[i * std::size_t(k) + std::size_t(n)] * s.matrices[batch.joints[i * std::size_t(k) + std::size_t(n)]];
    s.outPositions[v] = glm::vec3(blended * glm::vec4(s.positions[v], 1.0f));
    if (s.normals) s.outNormals[v] = glm::mat3(blended) * s.normals[v];
  }
}

}  // namespace kernels

namespace {

struct DualQuaternion {
  glm::quat real, dual;
};

// A rigid matrix as a unit dual quaternion: rotation q, translation t → (q, ½·t·q).
DualQuaternion toDualQuaternion(const glm::mat4& m) {
  const glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(m)));
  const glm::vec3 t(m[3]);
  return {q, 0.5f * (glm::quat(0.0f, t.x, t.y, t.z) * q)};
}

void skinDualQuaternion(const SkinningJob& job) {
  // Kept per thread between calls: a player skinning every frame allocates nothing.
  thread_local std::vector<DualQuaternion> joints;
  joints.resize(job.matrices.size());
  for (std::size_t j = 0; j < joints.size(); ++j) joints[j] = toDualQuaternion(job.matrices[j]);
  for (int k = 1; k <= kMaxInfluences; ++k) {
    const SkinWeights::Batch& batch = job.weights->batches[std::size_t(k - 1)];
    for (std::size_t i = 0; i < batch.vertices.size(); ++i) {
      const std::uint32_t v = batch.vertices[i];
      const DualQuaternion& first = joints[batch.joints[i * std::size_t(k)]];
      glm::quat real(0, 0, 0, 0), dual(0, 0, 0, 0);
      for (int n = 0; n < k; ++n) {
        const DualQuaternion& dq = joints[batch.joints[i * std::size_t(k) + std::size_t(n)]];
        float w = batch.weights[i * std::size_t(k) + std::size_t(n)];
        // Hemisphere alignment: q and −q are one rotation; blend them on the same side.
        if (glm::dot(first.real, dq.real) < 0.0f) w = -w;
        real += w * dq.real;
        dual += w * dq.dual;
      }
      const float length = glm::length(real);
      real /= length;
      dual /= length;
      const glm::vec3 r(real.x, real.y, real.z), d(dual.x, dual.y, dual.z);
      const glm::vec3 translation = 2.0f * (real.w * d - dual.w * r + glm::cross(r, d));
      job.outPositions[v] = real * job.positions[v] + translation;
      if (!job.normals.empty()) job.outNormals[v] = real * job.normals[v];
    }
  }
}

}  // namespace

SimdPath bestSimdPath() {
  static const SimdPath best = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return SimdPath::Avx2;
    return SimdPath::Sse2;
  }();
  return best;
}

const char* toString(SimdPath path) {
  switch (path) {
    case SimdPath::Scalar: return "scalar";
    case SimdPath::Sse2: return "SSE2";
    case SimdPath::Avx2: return "AVX2+FMA";
  }
  return "scalar";
}

bool SkinningJob::validate() const {
  if (!weights || weights->vertexCount != positions.size() || outPositions.size() != positions.size()) return false;
  if (!normals.empty() && (normals.size() != positions.size() || outNormals.size() != normals.size())) return false;
  if (normals.empty() && !outNormals.empty()) return false;
  return !matrices.empty() && weights->maxJoint < matrices.size();
}

bool SkinningJob::run(SkinningMethod method, SimdPath path) const {
  if (!validate()) return false;
  if (method == SkinningMethod::DualQuaternion) {
    skinDualQuaternion(*this);
    return true;
  }
  if (path == SimdPath::Avx2 && bestSimdPath() != SimdPath::Avx2) path = SimdPath::Sse2;
  const kernels::Streams streams{matrices.data(), positions.data(), normals.empty() ? nullptr : normals.data(),
                                 outPositions.data(), outNormals.empty() ? nullptr : outNormals.data()};
  for (int k = 1; k <= kMaxInfluences; ++k) {
    const SkinWeights::Batch& batch = weights->batches[std::size_t(k - 1)];
    if (batch.vertices.empty()) continue;
    switch (path) {
      case SimdPath::Scalar: kernels::skinScalar(batch, k, streams); break;
      case SimdPath::Sse2: kernels::skinSse2(batch, k, streams); break;
      case SimdPath::Avx2: kernels::skinAvx2(batch, k, streams); break;
    }
  }
  return true;
}

}  // namespace avatara::body
