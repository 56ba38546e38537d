// Parsing CMU 01_01.bvh (31 joints, 2,752 frames): our parser and assimp's importer in the same
// run, and the ratio between them. Budget: ours ≥ 5× faster.
#include <benchmark/benchmark.h>

#include <chrono>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include "runtime/body/bvh.h"
#include "runtime/core/data_path.h"

namespace {

std::string cmu0101() {
  static const std::string path = [] {
    auto found = avatara::DataSearchPath::fromEnvironment().resolve("BVH/01_01.bvh", "/");
    return found ? found->string() : std::string();
  }();
  return path;
}

void BM_BvhParse_Avatara(benchmark::State& state) {
  for (auto _ : state) {
    auto motion = avatara::body::readBvh(cmu0101());
    if (!motion) {
      state.SkipWithError(motion.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(motion->values.data());
  }
}
BENCHMARK(BM_BvhParse_Avatara)->Unit(benchmark::kMillisecond);

void BM_BvhParse_Assimp(benchmark::State& state) {
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(cmu0101(), 0);
    if (!scene) {
      state.SkipWithError(importer.GetErrorString());
      break;
    }
    benchmark::DoNotOptimize(scene->mAnimations);
  }
}
BENCHMARK(BM_BvhParse_Assimp)->Unit(benchmark::kMillisecond);

// Both in one loop, alternating, so that the ratio sees the same machine state.
void BM_BvhParse_SpeedupOverAssimp(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  double ours = 0.0, theirs = 0.0;
  for (auto _ : state) {
    const auto a = Clock::now();
    auto motion = avatara::body::readBvh(cmu0101());
    const auto b = Clock::now();
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(cmu0101(), 0);
    const auto c = Clock::now();
    benchmark::DoNotOptimize(scene);
    if (!motion || !scene) {
      state.SkipWithError("cannot read 01_01.bvh");
      break;
    }
    ours += std::chrono::duration<double, std::milli>(b - a).count();
    theirs += std::chrono::duration<double, std::milli>(c - b).count();
  }
  state.counters["avatara_ms"] = ours / double(state.iterations());
  state.counters["assimp_ms"] = theirs / double(state.iterations());
  state.counters["speedup"] = ours > 0.0 ? theirs / ours : 0.0;
}
BENCHMARK(BM_BvhParse_SpeedupOverAssimp)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
