// Loading the sample avatar: XML description, assimp import of human.zae (13,380 + 1,064
// vertices), welding, normals, region selection and landmark snapping.
#include <benchmark/benchmark.h>

#include "bench_support.h"

static void BM_LoadSampleAvatar(benchmark::State& state) {
  for (auto _ : state) {
    auto avatar = avatara::bench::loadSample();
    if (!avatar) {
      state.SkipWithError(avatar.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(avatar->vertexCount());
  }
}
BENCHMARK(BM_LoadSampleAvatar)->Unit(benchmark::kMillisecond);
