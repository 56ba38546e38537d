// Skinning (paper eq. 6): V' = Σ_j w_j · M_j · L_j⁻¹ · V, for positions and normals. The caller
// passes the skinning matrices M_j · L_j⁻¹ (animated joint transform times inverse bind).
// Linear blend skinning blends the matrices and transforms once, in SIMD: an SSE2 path that any
// x86-64 runs, and AVX2+FMA and AVX-512 paths chosen at run time. Dual-quaternion skinning is the option
// for joints that twist, where LBS collapses the volume ("candy wrapper").
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/body/skin_weights.h"

namespace avatara::body {

enum class SkinningMethod { LinearBlend, DualQuaternion };
enum class SimdPath { Scalar, Sse2, Avx2, Avx512 };

// The best path this CPU runs. A path asked of a CPU without it falls back to the best it has.
SimdPath bestSimdPath();
const char* toString(SimdPath path);

// From this many vertices a job is shared among the cores (BM_SkinLbs4_Avx2 at 100k vertices:
// ~450 µs alone; a thread starts in ~30 µs).
inline constexpr std::size_t kParallelSkinningVertices = 50000;

// A frame's skinning matrices prepared once for every job that skins with them (a body and
// each of its garments): the 64-byte-aligned copy the SIMD paths load (glm::mat4 promises four
// bytes), and for dual quaternions each joint's unit dual quaternion and the table of joint
// pairs whose rotations lie in opposite hemispheres. A job without one prepares its own.
class SkinningPalette {
 public:
  // `opposites`: make the table too (up to kMaxTableJoints joints; it costs J² dot products).
  void prepare(std::span<const glm::mat4> matrices, bool dualQuaternions, bool opposites = true);
  static constexpr std::size_t kMaxTableJoints = 128;  // 16 KB of signs, within the first-level cache

  std::size_t size() const { return joints_; }
  bool hasDualQuaternions() const { return !dual_.empty() || joints_ == 0; }
  const float* aligned() const { return aligned_.empty() ? nullptr : aligned_.front().m; }
  const float* dualQuaternions() const { return dual_.data(); }    // eight floats per joint
  const std::uint8_t* opposites() const { return opposite_.empty() ? nullptr : opposite_.data(); }  // [a·size() + b]

 private:
  struct alignas(64) Matrix {
    float m[16];
  };
  std::vector<Matrix> aligned_;
  std::vector<float> dual_;
  std::vector<std::uint8_t> opposite_;
  std::size_t joints_ = 0;
};

// How many influences dual-quaternion skinning of `weights` tests against their vertex's
// first: what a palette's table of joint pairs (J² of them) replaces.
std::size_t hemisphereTests(const SkinWeights& weights);

struct SkinningJob {
  std::span<const glm::mat4> matrices;   // per joint: M_j · L_j⁻¹, rigid (no shear)
  const SkinWeights* weights = nullptr;
  std::span<const glm::vec3> positions;  // rest
  std::span<const glm::vec3> normals;    // rest, may be empty
  // The outputs may be the inputs themselves (skinning in place): each vertex is read before
  // it is written, and by one thread.
  std::span<glm::vec3> outPositions;
  std::span<glm::vec3> outNormals;       // same size as normals, or empty
  // Optional: these matrices, prepared (the same ones: the caller's word). Null, or one
  // prepared without what the method needs, and run() prepares its own.
  const SkinningPalette* palette = nullptr;

  // False when sizes disagree or a joint index is out of range.
  bool validate() const;
  // Validates, then skins; returns false (and does nothing) when invalid. `threads`: how many
  // share the vertices (the result is the same to the bit for any number); 0 chooses: one per
  // core from kParallelSkinningVertices up, else the calling thread alone, since starting a
  // thread costs more than it saves on a smaller mesh.
  bool run(SkinningMethod method = SkinningMethod::LinearBlend, SimdPath path = bestSimdPath(), std::size_t threads = 0) const;
};

}  // namespace avatara::body
