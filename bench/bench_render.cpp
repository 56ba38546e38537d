// Rendering the whole sample avatar at 1280x720 offscreen, per frame: streaming the evaluated
// positions and normals, drawing with 4x multisampling, resolving, and waiting for the GPU
// (llvmpipe under Xvfb here). The readback variant adds glReadPixels, as video export does.
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "render/offscreen_renderer.h"
#include "runtime/model/avatar_frame.h"

namespace {

using namespace avatara;

struct RenderFixture {
  render::GuiSession gui;
  std::unique_ptr<render::OffscreenRenderer> renderer;
  model::AvatarFrame frame;
  std::string error;

  explicit RenderFixture(int samples) {
    render::RenderOptions options;
    options.samples = samples;
    auto created = render::OffscreenRenderer::create(options);
    if (!created) {
      error = created.error().message;
      return;
    }
    renderer = std::move(created).value();
    if (auto loaded = renderer->load(bench::sampleAvatar()); !loaded) error = loaded.error().message;
    frame = model::restFrame(bench::sampleAvatar());
  }
};

void renderFrames(benchmark::State& state, bool readBack) {
  static RenderFixture fixture4(4);
  static RenderFixture fixture0(0);
  RenderFixture& fixture = state.range(0) == 4 ? fixture4 : fixture0;
  if (!fixture.error.empty()) {
    state.SkipWithError(fixture.error.c_str());
    return;
  }
  const render::Camera camera = render::frameAvatar(bench::sampleAvatar(), render::CameraPreset::Body, 1280.0f / 720.0f);
  for (auto _ : state) {
    if (auto drawn = fixture.renderer->draw(fixture.frame, camera); !drawn) {
      state.SkipWithError(drawn.error().message.c_str());
      break;
    }
    if (readBack) benchmark::DoNotOptimize(fixture.renderer->readImage().rgba.data());
    else fixture.renderer->finish();
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(fixture.renderer->glRenderer() + ", 1280x720, " + std::to_string(state.range(0)) + "x MSAA");
}

void BM_RenderAvatar1280x720(benchmark::State& state) { renderFrames(state, false); }
void BM_RenderAvatar1280x720_ReadBack(benchmark::State& state) { renderFrames(state, true); }

}  // namespace

BENCHMARK(BM_RenderAvatar1280x720)->Arg(4)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderAvatar1280x720_ReadBack)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
