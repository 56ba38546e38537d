// The levels of detail of the sample avatar (plugins/openmesh/levels_of_detail.h), per level:
// its triangles, the CPU cost of a whole avatar frame (face pose, the CMU walk's pose, skinning),
// frames per second drawn in software (llvmpipe under Xvfb, the body view at 640x640 with the
// post-process smoothing, as the videos are made) and how far the face departs from the full
// mesh's — at rest, and in how a smile and the viseme of "a" move it (largest over the head's
// vertices, mm). Making all the levels is timed too.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "bench_support.h"
#include "plugins/openmesh/levels_of_detail.h"
#include "render/offscreen_renderer.h"
#include "runtime/model/level_of_detail.h"
#include "whole_frame.h"

namespace {

using namespace avatara;

const std::vector<model::Avatar>& levels() {
  static const std::vector<model::Avatar> made = [] {
    auto built = plugins::makeLevels(bench::sampleAvatar());
    if (!built) {
      std::fprintf(stderr, "%s\n", built.error().message.c_str());
      std::exit(1);
    }
    return std::move(built).value();
  }();
  return made;
}

// A face pose's displacement on the full skin against the level's, over the head region.
model::SurfaceDeviation faceDeviation(const model::Avatar& level, const face::FaceModel& face,
                                      const face::FaceModel& fullFace, const face::FaceBlend& onLevel,
                                      const face::FaceBlend& onFull) {
  const model::Avatar& full = bench::sampleAvatar();
  const std::size_t skin = fullFace.rig.faceMesh();
  model::AvatarFrame a = model::restFrame(full), b = model::restFrame(level);
  face::evaluate(full, fullFace.rig, onFull.pose(), a);
  face::evaluate(level, face.rig, onLevel.pose(), b);
  const model::Region* head = full.findRegion("head");
  return model::surfaceDeviation(full.meshAt(skin)->mesh, a.meshes[skin].positions, level.meshAt(skin)->mesh,
                                 b.meshes[skin].positions, head ? std::span(head->vertices) : std::span<const std::uint32_t>{});
}

void BM_LevelFrame(benchmark::State& state) {
  const model::Avatar& avatar = levels()[std::size_t(state.range(0))];
  auto face = face::loadFaceModel(avatar);
  auto fullFace = face::loadFaceModel(bench::sampleAvatar());
  if (!face || !fullFace) {
    state.SkipWithError("the sample avatar's face does not load");
    return;
  }
  face::FaceBlend smile(face->rig, face->bound), smileFull(fullFace->rig, fullFace->bound);
  smile.addActionUnits({{6, 1.0f}, {12, 1.0f}});
  smileFull.addActionUnits({{6, 1.0f}, {12, 1.0f}});
  face::FaceBlend vowel(face->rig, face->bound), vowelFull(fullFace->rig, fullFace->bound);
  vowel.addViseme(*face->bound.viseme(9));
  vowelFull.addViseme(*fullFace->bound.viseme(9));
  const auto smiled = faceDeviation(avatar, *face, *fullFace, smile, smileFull);
  const auto said = faceDeviation(avatar, *face, *fullFace, vowel, vowelFull);

  bench::timeWholeFrames(state, avatar, *face);
  state.counters["triangles"] = double(avatar.triangleCount());
  state.counters["share"] = model::kLevelShares[std::size_t(state.range(0))];
  state.counters["face_rest_mm"] = double(smiled.rest) * 1e3;
  state.counters["smile_mm"] = double(smiled.motion) * 1e3;
  state.counters["viseme_a_mm"] = double(said.motion) * 1e3;
}
BENCHMARK(BM_LevelFrame)->ArgName("level")->DenseRange(0, int(model::kLevelShares.size()) - 1)->Unit(benchmark::kMicrosecond);

// Draws `avatar` in a loop (once untimed first: shaders are compiled on first use).
void drawFrames(benchmark::State& state, const model::Avatar& avatar, int width, int height, render::CameraPreset preset,
                render::DrawOptions::Antialias antialias) {
  static render::GuiSession gui;
  auto renderer = render::OffscreenRenderer::create({width, height, 4});
  if (!renderer) {
    state.SkipWithError(renderer.error().message.c_str());
    return;
  }
  if (auto loaded = (*renderer)->load(avatar); !loaded) {
    state.SkipWithError(loaded.error().message.c_str());
    return;
  }
  const model::AvatarFrame frame = model::restFrame(avatar);
  const render::Camera camera = render::frameAvatar(bench::sampleAvatar(), preset, float(width) / float(height));
  render::DrawOptions options;
  options.antialias = antialias;
  if (auto drawn = (*renderer)->draw(frame, camera, options); !drawn) {
    state.SkipWithError(drawn.error().message.c_str());
    return;
  }
  (*renderer)->finish();
  for (auto _ : state) {
    if (auto drawn = (*renderer)->draw(frame, camera, options); !drawn) {
      state.SkipWithError(drawn.error().message.c_str());
      break;
    }
    (*renderer)->finish();
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles"] = double(avatar.triangleCount());
  state.counters["px_tall"] = render::projectedHeight(camera, bench::sampleAvatar().bounds(), float(width) / float(height), height);
}

void BM_LevelRender(benchmark::State& state) {
  drawFrames(state, levels()[std::size_t(state.range(0))], 640, 640, render::CameraPreset::Body,
             render::DrawOptions::Antialias::PostProcess);
  state.SetLabel("body 640x640, post-process AA");
}
BENCHMARK(BM_LevelRender)->ArgName("level")->DenseRange(0, int(model::kLevelShares.size()) - 1)->Unit(benchmark::kMillisecond)->MinTime(0.5)->UseRealTime();

// As `--lod auto` draws: the level the selector picks for the avatar's height in the picture.
// Arguments: view (1 bust, 2 body), size (0: 640x640, 1: 1280x720), smoothing (0 none, 1 4x
// MSAA, 2 post-process), as BM_RenderAvatar's, which draws the whole mesh.
void BM_RenderAutomaticLevel(benchmark::State& state) {
  const int width = state.range(1) == 0 ? 640 : 1280, height = state.range(1) == 0 ? 640 : 720;
  const render::CameraPreset preset = state.range(0) == 1 ? render::CameraPreset::Bust : render::CameraPreset::Body;
  const render::Camera camera = render::frameAvatar(bench::sampleAvatar(), preset, float(width) / float(height));
  model::LevelSelector selector;
  const std::size_t level =
      selector.select(render::projectedHeight(camera, bench::sampleAvatar().bounds(), float(width) / float(height), height));
  const render::DrawOptions::Antialias modes[] = {render::DrawOptions::Antialias::None, render::DrawOptions::Antialias::Multisample,
                                                  render::DrawOptions::Antialias::PostProcess};
  drawFrames(state, levels()[level], width, height, preset, modes[state.range(2)]);
  state.counters["level"] = double(level);
  const char* names[] = {"no antialiasing", "4x MSAA", "post-process AA"};
  state.SetLabel(std::string(state.range(0) == 1 ? "bust " : "body ") + std::to_string(width) + "x" + std::to_string(height) +
                 ", " + names[state.range(2)]);
}
BENCHMARK(BM_RenderAutomaticLevel)
    ->ArgNames({"view", "size", "aa"})
    ->ArgsProduct({{1, 2}, {0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5)
    ->UseRealTime();

void BM_MakeLevels(benchmark::State& state) {
  for (auto _ : state) {
    auto built = plugins::makeLevels(bench::sampleAvatar());
    if (!built) {
      state.SkipWithError(built.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(built->data());
  }
}
BENCHMARK(BM_MakeLevels)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
