// Exporting the sample avatar as glTF binary with every morph target (204: Oculus visemes, ARKit
// shapes, the 20 visemes, 70 expressions, 47 channels), its paint baked to a 2048² texture; budget 5 s. And
// the baking of the targets alone, the part that grows with the knowledge base.
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "plugins/gltf/gltf_export.h"
#include "plugins/gltf/morph_targets.h"
#include "plugins/gltf/occlusion.h"
#include "runtime/face/face_model.h"

namespace {

struct Sample {
  avatara::model::Avatar avatar;
  avatara::face::FaceModel face;
};

const Sample* sample() {
  static const std::optional<Sample> loaded = []() -> std::optional<Sample> {
    auto avatar = avatara::bench::loadSample();
    if (!avatar) return std::nullopt;
    auto face = avatara::face::loadFaceModel(*avatar);
    if (!face) return std::nullopt;
    return Sample{std::move(*avatar), std::move(*face)};
  }();
  return loaded ? &*loaded : nullptr;
}

// The sample, or null with the benchmark marked as skipped.
const Sample* sampleOrSkip(benchmark::State& state) {
  const Sample* s = sample();
  if (!s) state.SkipWithError("the sample avatar does not load");
  return s;
}

}  // namespace

static void BM_ExportSampleGlb(benchmark::State& state) {
  const Sample* s = sampleOrSkip(state);
  if (!s) return;
  static const avatara::bench::ScratchFolder folder("avatara-bench-export");
  std::size_t bytes = 0;
  for (auto _ : state) {
    auto written = avatara::gltf::writeGlb(s->avatar, &s->face, folder.path / "sample.glb");
    if (!written) {
      state.SkipWithError(written.error().message.c_str());
      break;
    }
    bytes = written->bytes;
  }
  state.counters["MB"] = double(bytes) / 1e6;
}
BENCHMARK(BM_ExportSampleGlb)->Unit(benchmark::kMillisecond);

static void BM_BakeMorphTargets(benchmark::State& state) {
  const Sample* s = sampleOrSkip(state);
  if (!s) return;
  std::size_t targets = 0;
  for (auto _ : state) targets = avatara::gltf::bakeTargets(s->avatar, s->face).recipes.size();
  state.counters["targets"] = double(targets);
}
BENCHMARK(BM_BakeMorphTargets)->Unit(benchmark::kMillisecond);

// The ambient occlusion the export bakes by ray casting (the head's vertices, 48 directions each, as the renderer's bake).
static void BM_BakeExposure(benchmark::State& state) {
  const Sample* s = sampleOrSkip(state);
  if (!s) return;
  for (auto _ : state) benchmark::DoNotOptimize(avatara::gltf::bakeExposure(s->avatar).size());
}
BENCHMARK(BM_BakeExposure)->Unit(benchmark::kMillisecond);
