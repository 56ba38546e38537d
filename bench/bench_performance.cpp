// The player and the recording path, end to end. A frame of a spliced performance through the runtime's
// PerformancePlayer — the sample script's visemes, expressions, head and gaze, gestures spliced
// from a motion database of the sample's keyed gestures, skinning of the whole avatar — with
// its allocations counted (budget ≤ 1 ms CPU, none). And the video encoding rate: frames per
// second streamed raw into ffmpeg through a pipe, against the PNG-per-frame path it replaced.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include <unistd.h>

#include "bench_support.h"
#include "motiondb/clip_import.h"
#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "plugins/assimp/assimp_clip_importer.h"
#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_video.h"
#include "render/frame_recorder.h"
#include "render/frame_sink.h"
#include "render/offscreen_renderer.h"
#include "runtime/body/rig.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/player/performance_player.h"

#include "../tests/support/allocation_count.h"

namespace {

using namespace avatara;
namespace fs = std::filesystem;

template <typename T>
T orExit(Result<T> r) {
  if (!r) std::fprintf(stderr, "%s\n", r.error().message.c_str()), std::exit(1);
  return std::move(r).value();
}

struct Performance {
  bench::ScratchFolder folder{"avatara-bench-performance"};  // first, so it goes last
  face::FaceModel face;
  pipeline::Job job;
};

Performance& performance() {
  static Performance p = [] {
    Performance out;
    const model::Avatar& avatar = bench::sampleAvatar();
    out.face = orExit(face::loadFaceModel(avatar));
    auto db = orExit(motiondb::Database::create(out.folder.path / "gestures.db", "makehuman", avatar.rig()->skeleton, avatar.jointMaps()));
    const io::ClipImporters importers = plugins::clipImporters();
    for (const auto& entry : fs::directory_iterator(std::string(AVATARA_SOURCE_DIR) + "/samples/motions"))
      if (entry.path().extension() == ".xml") orExit(db.importClip(orExit(motiondb::clipFromFile(db, entry.path(), importers))));
    orExit(db.buildGraph({}));
    auto engine = orExit(plugins::EspeakEngine::create());
    pipeline::ScheduleRequest request;
    request.script = std::string(AVATARA_SOURCE_DIR) + "/samples/scripts/welcome.xml";
    auto scheduler = orExit(pipeline::Scheduler::create(avatar, *engine, request));
    out.job = orExit(scheduler->wait());
    return out;
  }();
  return p;
}

void BM_SplicedPerformanceFrame(benchmark::State& state) {
  Performance& p = performance();
  const model::Avatar& avatar = bench::sampleAvatar();
  // The player over the loaded face, with the script's gestures spliced from the database; with
  // Arg(1) the procedural layers too (blinks, saccades, accents, breathing, sway), so the two
  // rows show what they cost.
  const bool alive = state.range(0) != 0;
  player::PerformancePlayer player(avatar, &p.face, *p.job.schedule,
                                   {.audioDuration = p.job.audio->duration(), .blinks = alive, .life = alive});
  {
    auto db = orExit(motiondb::Database::open(p.folder.path / "gestures.db"));
    auto library = orExit(motiondb::DatabaseUnitLibrary::load(db));
    orExit(player.realiseGestures(*library));
  }
  model::AvatarFrame frame = model::restFrame(avatar);
  const std::size_t frames = player.frameCount(30.0);
  player.evaluate(player.begin(), frame);
  std::size_t f = 0;
  const long before = test::allocationCount();
  for (auto _ : state) {
    player.evaluate(player.timeOfFrame(f, 30.0), frame);
    benchmark::DoNotOptimize(frame.meshes[0].positions.data());
    f = (f + 1) % frames;
  }
  state.counters["allocs_per_frame"] = double(test::allocationCount() - before) / double(std::max<std::int64_t>(1, state.iterations()));
  state.counters["gestures"] = double(player.bodyLanguage()->splice.units.size());
  state.counters["frames"] = double(frames);
}
BENCHMARK(BM_SplicedPerformanceFrame)->ArgName("life")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// 30 distinct frames of the performance, rendered once at 640x640, to encode again and again.
const std::vector<render::Image>& renderedFrames() {
  static const std::vector<render::Image> images = [] {
    Performance& p = performance();
    const model::Avatar& avatar = bench::sampleAvatar();
    static render::GuiSession gui;  // for the program's life: other benchmarks render too
    auto renderer = orExit(render::OffscreenRenderer::create({640, 640, 4}));
    orExit(renderer->load(avatar));
    player::PerformancePlayer player(avatar, &p.face, *p.job.schedule, {p.job.audio->duration()});
    model::AvatarFrame frame = model::restFrame(avatar);
    const render::Camera camera = render::frameAvatar(avatar, render::CameraPreset::Face, 1.0f);
    std::vector<render::Image> out;
    for (std::size_t f = 0; f < 30; ++f) {
      player.evaluate(player.timeOfFrame(f, 30.0), frame);
      out.push_back(orExit(renderer->render(frame, camera)));
    }
    return out;
  }();
  return images;
}

constexpr std::size_t kEncodedFrames = 90;

void BM_VideoEncodeThroughPipe(benchmark::State& state) {
  const auto& images = renderedFrames();
  const fs::path out = performance().folder.path / "pipe.mp4";
  for (auto _ : state) {
    auto video = orExit(plugins::openVideo(out, {30.0}));
    for (std::size_t f = 0; f < kEncodedFrames; ++f) orExit(video->write(images[f % images.size()]));
    orExit(video->finish());
  }
  state.counters["frames_per_s"] = benchmark::Counter(double(state.iterations() * kEncodedFrames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VideoEncodeThroughPipe)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// The video path as `say` runs it once the speech is synthesised: every frame of the sample
// script's performance evaluated, drawn (bust view), smoothed, read back and streamed into
// ffmpeg with the sound. Arguments: size (0: 640x640, say's default; 1: 1280x720), smoothing
// (1: 4x multisampling, 2: the post-process, say's default). "realtime" is the performance's
// length over the time taken: above 1, faster than real time.
void BM_RecordVideo(benchmark::State& state) {
  Performance& p = performance();
  const model::Avatar& avatar = bench::sampleAvatar();
  static render::GuiSession gui;
  const int width = state.range(0) == 0 ? 640 : 1280, height = state.range(0) == 0 ? 640 : 720;
  auto renderer = orExit(render::OffscreenRenderer::create({width, height, 4}));
  orExit(renderer->load(avatar));
  player::PerformancePlayer player(avatar, &p.face, *p.job.schedule, {p.job.audio->duration()});
  const double fps = 30.0;
  const render::Timeline timeline{player.begin(), fps, player.frameCount(fps)};
  const render::Camera camera = render::frameAvatar(avatar, render::CameraPreset::Bust, float(width) / float(height));
  render::DrawOptions draw;
  draw.antialias = state.range(1) == 1 ? render::DrawOptions::Antialias::Multisample : render::DrawOptions::Antialias::PostProcess;
  model::AvatarFrame frame = model::restFrame(avatar);
  const fs::path out = p.folder.path / "recorded.mp4";
  for (auto _ : state) {
    auto video = orExit(plugins::openVideo(out, {fps, p.job.audio.get(), player.lead(), double(timeline.frames) / fps}));
    orExit(render::recordFrames(*renderer, camera, draw, timeline, [&](double t, model::AvatarFrame& f) { player.evaluate(t, f); },
                                frame, *video));
  }
  const double seconds = double(timeline.frames) / fps;
  state.counters["frames_per_s"] = benchmark::Counter(double(state.iterations() * timeline.frames), benchmark::Counter::kIsRate);
  state.counters["realtime"] = benchmark::Counter(double(state.iterations()) * seconds, benchmark::Counter::kIsRate);
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) + (state.range(1) == 1 ? ", 4x MSAA" : ", post-process AA") +
                 ", " + std::to_string(timeline.frames) + " frames");
}
BENCHMARK(BM_RecordVideo)->ArgNames({"size", "aa"})->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// What `say` did before: every frame a PNG on disk, then ffmpeg reading the folder.
void BM_VideoEncodeThroughPngFiles(benchmark::State& state) {
  const auto& images = renderedFrames();
  const fs::path folder = performance().folder.path / "png";
  const fs::path out = performance().folder.path / "png.mp4";
  for (auto _ : state) {
    auto sink = orExit(render::pngFolder(folder));
    for (std::size_t f = 0; f < kEncodedFrames; ++f) orExit(sink->write(images[f % images.size()]));
    orExit(sink->finish());  // the frames appear in the folder only now
    const std::string command = "ffmpeg -nostdin -y -loglevel error -framerate 30 -i '" + (folder / "frame_%05d.png").string() +
                                "' -c:v libx264 -preset medium -pix_fmt yuv420p -f mp4 '" + out.string() + "'";
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError("ffmpeg failed");
      return;
    }
    fs::remove_all(folder);
  }
  state.counters["frames_per_s"] = benchmark::Counter(double(state.iterations() * kEncodedFrames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VideoEncodeThroughPngFiles)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
