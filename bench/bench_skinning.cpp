// Skinning throughput: 100,000 vertices, 4 influences each, positions and normals, one thread,
// per SIMD path. Against ozz-animation (built beside the tree, scripts/ozz_side_by_side.sh):
// SSE2 ≥ 1.2x ozz at the same flags, the best path ≥ 1.3x ozz built -march=native.
// Also forward kinematics of the CMU skeleton, per frame.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/body/bvh.h"
#include "runtime/body/skinning.h"
#include "runtime/core/data_path.h"

namespace {

using namespace avatara::body;

struct SkinFixture {
  std::vector<glm::vec3> positions, normals, outPositions, outNormals;
  std::vector<glm::mat4> matrices;
  SkinWeights weights;

  explicit SkinFixture(std::size_t vertices, int influences) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_int_distribution<int> joint(0, 63);
    for (int j = 0; j < 64; ++j) {
      glm::mat4 m = glm::rotate(glm::mat4(1.0f), unit(random) * 3.0f, glm::normalize(glm::vec3(unit(random), unit(random), unit(random)) + 0.01f));
      m[3] = glm::vec4(unit(random), unit(random), unit(random), 1.0f);
      matrices.push_back(m);
    }
    std::vector<VertexInfluences> influence(vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
      positions.emplace_back(unit(random), unit(random), unit(random));
      normals.push_back(glm::normalize(glm::vec3(unit(random), unit(random), unit(random)) + 0.01f));
      for (int k = 0; k < influences; ++k) influence[v][std::size_t(k)] = {std::uint16_t(joint(random)), 0.1f + 0.2f * float(k)};
    }
    weights = SkinWeights::fromInfluences(influence);
    outPositions.resize(vertices);
    outNormals.resize(vertices);
  }

  SkinningJob job() {
    return SkinningJob{matrices, &weights, positions, normals, outPositions, outNormals};
  }
};

// `threads` 1: one thread, the figure to compare with other libraries' kernels; 0: shared
// among the cores as a player's large mesh is (timed in real time then).
void skin(benchmark::State& state, SimdPath path, SkinningMethod method, std::size_t threads = 1) {
  static SkinFixture fixture(100'000, 4);
  if (path > bestSimdPath()) {
    state.SkipWithError((std::string("this CPU has no ") + toString(path)).c_str());
    return;
  }
  const SkinningJob job = fixture.job();
  for (auto _ : state) {
    job.run(method, path, threads);
    benchmark::DoNotOptimize(fixture.outPositions.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(fixture.positions.size()));
  state.counters["Mvertices_per_s"] =
      benchmark::Counter(double(state.iterations()) * double(fixture.positions.size()) / 1e6, benchmark::Counter::kIsRate);
}

void BM_SkinLbs4_Scalar(benchmark::State& s) { skin(s, SimdPath::Scalar, SkinningMethod::LinearBlend); }
void BM_SkinLbs4_Sse2(benchmark::State& s) { skin(s, SimdPath::Sse2, SkinningMethod::LinearBlend); }
void BM_SkinLbs4_Avx2(benchmark::State& s) { skin(s, SimdPath::Avx2, SkinningMethod::LinearBlend); }
void BM_SkinLbs4_Avx512(benchmark::State& s) { skin(s, SimdPath::Avx512, SkinningMethod::LinearBlend); }
void BM_SkinDqs4_Scalar(benchmark::State& s) { skin(s, SimdPath::Scalar, SkinningMethod::DualQuaternion); }
void BM_SkinDqs4_Avx2(benchmark::State& s) { skin(s, SimdPath::Avx2, SkinningMethod::DualQuaternion); }
BENCHMARK(BM_SkinLbs4_Scalar)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinLbs4_Sse2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinLbs4_Avx2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinLbs4_Avx512)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinDqs4_Scalar)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinDqs4_Avx2)->Unit(benchmark::kMicrosecond);
void BM_SkinLbs4_Avx2_AllCores(benchmark::State& s) { skin(s, SimdPath::Avx2, SkinningMethod::LinearBlend, 0); }
void BM_SkinDqs4_Avx2_AllCores(benchmark::State& s) { skin(s, SimdPath::Avx2, SkinningMethod::DualQuaternion, 0); }
BENCHMARK(BM_SkinLbs4_Avx2_AllCores)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_SkinDqs4_Avx2_AllCores)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_ForwardKinematicsCmu(benchmark::State& state) {
  auto path = avatara::DataSearchPath::fromEnvironment().resolve("BVH/01_01.bvh", "/");
  auto motion = path ? readBvh(*path) : avatara::Result<BvhMotion>(avatara::Error{"no 01_01.bvh"});
  if (!motion) {
    state.SkipWithError(motion.error().message.c_str());
    return;
  }
  const Clip clip = motion->toClip();
  std::vector<JointPose> pose(clip.jointCount);
  std::vector<glm::mat4> model(clip.jointCount);
  float t = 0.0f;
  for (auto _ : state) {
    clip.sample(t, pose);
    localToModel(motion->skeleton, pose, model);
    benchmark::DoNotOptimize(model.data());
    t = t > clip.duration() ? 0.0f : t + 1.0f / 30.0f;
  }
  state.counters["joints"] = double(clip.jointCount);
}
BENCHMARK(BM_ForwardKinematicsCmu)->Unit(benchmark::kMicrosecond);

}  // namespace
