// Rendering the whole sample avatar offscreen, per frame: streaming the evaluated positions and
// normals, drawing, smoothing the edges (4x multisampling and its resolve, or the post-process
// over a single-sampled picture, or nothing) and waiting for the GPU (llvmpipe under Xvfb
// here). The read-back variant adds glReadPixels, as video export does. Views and sizes are
// the videos': face, bust and body, at 640x640 (say's default) and 1280x720.
#include <benchmark/benchmark.h>

#include <map>

#include "bench_support.h"
#include "render/offscreen_renderer.h"
#include "runtime/model/avatar_frame.h"

namespace {

using namespace avatara;
using Antialias = render::DrawOptions::Antialias;

struct RenderFixture {
  render::GuiSession gui;
  std::unique_ptr<render::OffscreenRenderer> renderer;
  model::AvatarFrame frame;
  std::string error;

  RenderFixture(int width, int height) {
    auto created = render::OffscreenRenderer::create({width, height, 4});
    if (!created) {
      error = created.error().message;
      return;
    }
    renderer = std::move(created).value();
    if (auto loaded = renderer->load(bench::sampleAvatar()); !loaded) error = loaded.error().message;
    frame = model::restFrame(bench::sampleAvatar());
  }
};

RenderFixture& fixture(int width, int height) {
  static std::map<std::pair<int, int>, std::unique_ptr<RenderFixture>> fixtures;
  auto& made = fixtures[{width, height}];
  if (!made) made = std::make_unique<RenderFixture>(width, height);
  return *made;
}

// Arguments: view (0 face, 1 bust, 2 body), size (0: 640x640, 1: 1280x720), smoothing
// (0 none, 1 4x multisampling, 2 post-process).
void renderFrames(benchmark::State& state, bool readBack) {
  const int width = state.range(1) == 0 ? 640 : 1280, height = state.range(1) == 0 ? 640 : 720;
  RenderFixture& f = fixture(width, height);
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  const render::CameraPreset presets[] = {render::CameraPreset::Face, render::CameraPreset::Bust, render::CameraPreset::Body};
  const char* views[] = {"face", "bust", "body"};
  const Antialias modes[] = {Antialias::None, Antialias::Multisample, Antialias::PostProcess};
  const char* modeNames[] = {"no antialiasing", "4x MSAA", "post-process AA"};
  render::DrawOptions options;
  options.antialias = modes[state.range(2)];
  const render::Camera camera = render::frameAvatar(bench::sampleAvatar(), presets[state.range(0)], float(width) / float(height));
  // Once untimed: shaders are compiled and framebuffers made on first use.
  if (auto drawn = f.renderer->draw(f.frame, camera, options); !drawn) {
    state.SkipWithError(drawn.error().message.c_str());
    return;
  }
  f.renderer->finish();
  for (auto _ : state) {
    if (auto drawn = f.renderer->draw(f.frame, camera, options); !drawn) {
      state.SkipWithError(drawn.error().message.c_str());
      break;
    }
    if (readBack) benchmark::DoNotOptimize(f.renderer->readImage().rgba.data());
    else f.renderer->finish();
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(f.renderer->glRenderer() + ", " + views[state.range(0)] + " " + std::to_string(width) + "x" +
                 std::to_string(height) + ", " + modeNames[state.range(2)]);
}

void BM_RenderAvatar(benchmark::State& state) { renderFrames(state, false); }
void BM_RenderAvatar_ReadBack(benchmark::State& state) { renderFrames(state, true); }

}  // namespace

BENCHMARK(BM_RenderAvatar)
    ->ArgNames({"view", "size", "aa"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5)
    ->UseRealTime();
BENCHMARK(BM_RenderAvatar_ReadBack)
    ->ArgNames({"view", "size", "aa"})
    ->ArgsProduct({{1}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5)
    ->UseRealTime();
