// Avatara's SkinningJob against ozz-animation's, on the same data, in one binary: 100k
// vertices, 4 influences, positions and normals, 64 random rigid joints, one thread.
//
// Not part of the build (ozz is not a Debian package): scripts/ozz-side-by-side.sh builds ozz
// from a checkout at our flags and at -march=native, then this file against each. The kernels
// take turns run by run and each keeps its fastest of 300: on a shared virtual machine the
// minimum of interleaved runs is the figure that holds still.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "ozz/base/maths/simd_math.h"
#include "ozz/geometry/runtime/skinning_job.h"
#include "runtime/body/skinning.h"

using namespace avatara::body;

namespace {

constexpr std::size_t kVertices = 100000;
constexpr int kInfluences = 4;

struct Data {
  std::vector<glm::vec3> positions, normals, outPositions, outNormals;
  std::vector<glm::mat4> matrices;
  std::vector<ozz::math::Float4x4> ozzMatrices;
  std::vector<std::uint16_t> ozzJoints;
  std::vector<float> ozzWeights;  // the first three of each vertex; ozz implies the last
  SkinWeights weights;

  Data() {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_int_distribution<int> joint(0, 63);
    for (int j = 0; j < 64; ++j) {
      glm::mat4 m = glm::rotate(glm::mat4(1.0f), unit(random) * 3.0f,
                                glm::normalize(glm::vec3(unit(random), unit(random), unit(random)) + 0.01f));
      m[3] = glm::vec4(unit(random), unit(random), unit(random), 1.0f);
      matrices.push_back(m);
      ozz::math::Float4x4 o;
      std::memcpy(&o, &m, sizeof m);
      ozzMatrices.push_back(o);
    }
    std::vector<VertexInfluences> influences(kVertices);
    float total = 0.0f;
    for (int k = 0; k < kInfluences; ++k) total += 0.1f + 0.2f * float(k);
    for (std::size_t v = 0; v < kVertices; ++v) {
      positions.emplace_back(unit(random), unit(random), unit(random));
      normals.push_back(glm::normalize(glm::vec3(unit(random), unit(random), unit(random)) + 0.01f));
      for (int k = 0; k < kInfluences; ++k) {
        influences[v][std::size_t(k)] = {std::uint16_t(joint(random)), 0.1f + 0.2f * float(k)};
        ozzJoints.push_back(influences[v][std::size_t(k)].joint);
        if (k < kInfluences - 1) ozzWeights.push_back(influences[v][std::size_t(k)].weight / total);
      }
    }
    weights = SkinWeights::fromInfluences(influences);
    outPositions.resize(kVertices);
    outNormals.resize(kVertices);
  }

  ozz::geometry::SkinningJob ozzJob() {
    ozz::geometry::SkinningJob job;
    job.vertex_count = int(kVertices);
    job.influences_count = kInfluences;
    job.joint_matrices = ozz::make_span(ozzMatrices);
    job.joint_indices = ozz::make_span(ozzJoints);
    job.joint_indices_stride = kInfluences * sizeof(std::uint16_t);
    job.joint_weights = ozz::make_span(ozzWeights);
    job.joint_weights_stride = (kInfluences - 1) * sizeof(float);
    job.in_positions = {&positions[0].x, positions.size() * 3};
    job.in_normals = {&normals[0].x, normals.size() * 3};
    job.out_positions = {&outPositions[0].x, outPositions.size() * 3};
    job.out_normals = {&outNormals[0].x, outNormals.size() * 3};
    job.in_positions_stride = job.in_normals_stride = job.out_positions_stride = job.out_normals_stride = sizeof(glm::vec3);
    return job;
  }
};

}  // namespace

int main() {
  Data data;
  const ozz::geometry::SkinningJob ozzJob = data.ozzJob();
  if (!ozzJob.Validate()) {
    std::fprintf(stderr, "ozz refused the job\n");
    return 1;
  }
  const SkinningJob ours{data.matrices, &data.weights, data.positions, data.normals, data.outPositions, data.outNormals};
  struct Kernel {
    const char* name;
    SkinningMethod method;
    SimdPath path;
    double best = 1e9;
  };
  Kernel kernels[] = {{"ozz-animation", SkinningMethod::LinearBlend, SimdPath::Scalar},
                      {"Avatara LBS, SSE2", SkinningMethod::LinearBlend, SimdPath::Sse2},
                      {"Avatara LBS, AVX2", SkinningMethod::LinearBlend, SimdPath::Avx2},
                      {"Avatara LBS, AVX-512", SkinningMethod::LinearBlend, SimdPath::Avx512},
                      {"Avatara DQS, AVX2", SkinningMethod::DualQuaternion, SimdPath::Avx2}};
  for (int round = 0; round < 300; ++round)
    for (std::size_t k = 0; k < std::size(kernels); ++k) {
      const auto start = std::chrono::steady_clock::now();
      if (k == 0) ozzJob.Run();
      else ours.run(kernels[k].method, kernels[k].path, 1);
      asm volatile("" ::: "memory");
      kernels[k].best = std::min(kernels[k].best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  for (const Kernel& k : kernels) {
    const bool fellBack = k.path > bestSimdPath();
    std::printf("%-22s %6.1f M vertices/s  %.2fx ozz%s\n", k.name, double(kVertices) / k.best / 1e6, kernels[0].best / k.best,
                fellBack ? "  (this CPU lacks the path; ran its best)" : "");
  }
}
