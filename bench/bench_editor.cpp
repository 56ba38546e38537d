// The editor's budgets (issue: ≥ 30 FPS at 1280×720 under Mesa's software renderer while a
// muscle deforms the face live; a pick ≤ 2 ms on the sample), measured on the real viewport
// widget: each frame of the first re-evaluates the face with a new contraction, refits the
// picking tree, uploads, draws (without multisampling, as the viewport does while the scene
// changes), reads the picture back and paints it with the gizmos into the window. The
// antialiased frame the viewport draws once the scene is still is measured on its own, and so
// is a drag step's rebinding of the face rig to the edited layout.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include <unistd.h>

#include <QApplication>
#include <QTest>
#include <QUndoStack>

#include "editor/application.h"
#include "editor/document/avatar_document.h"
#include "editor/preview/performance_preview.h"
#include "motiondb/clip_import.h"
#include "motiondb/database.h"
#include "runtime/body/rig.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/player/performance_player.h"
#include "editor/editor_state.h"
#include "editor/tools/select_tool.h"
#include "editor/tools/tool_manager.h"
#include "editor/viewport/viewport.h"

using namespace avatara;

namespace {

const char* kSample = AVATARA_SOURCE_DIR "/samples/avatars/makehuman/avatar.xml";

struct Scene {
  std::unique_ptr<editor::AvatarDocument> document;
  editor::EditorState state;
  editor::ToolManager tools;
  std::unique_ptr<editor::Viewport> viewport;

  Scene() {
    auto opened = editor::AvatarDocument::open(kSample);
    if (!opened) qFatal("%s", opened.error().message.c_str());
    document = std::move(opened).value();
    tools.add(std::make_unique<editor::SelectTool>());
    viewport = std::make_unique<editor::Viewport>(editor::ToolContext{nullptr, &state, nullptr}, &tools);
    viewport->resize(1280, 720);
    viewport->show();
    if (!QTest::qWaitForWindowExposed(viewport.get())) qFatal("the viewport was not shown");
    viewport->setDocument(document.get());
    state.selectMuscle("zygomatic_major_left");
    if (!QTest::qWaitFor([&] { return viewport->framesDrawn() >= 1; }, 20000)) qFatal("the viewport drew nothing in 20 s");
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_EditorViewportLiveDeformation(benchmark::State& run) {
  Scene& s = scene();
  int frame = 0;
  for (auto _ : run) {
    s.state.setContraction("zygomatic_major_left", float(frame++ % 20) / 20.0f);  // evaluates the face
    s.viewport->repaint();  // draws, reads back (waiting for llvmpipe) and paints
  }
  run.counters["fps"] = benchmark::Counter(double(run.iterations()), benchmark::Counter::kIsRate);
  run.SetLabel(s.viewport->rendererName());
  run.counters["width"] = s.viewport->width();
  run.counters["height"] = s.viewport->height();
}
BENCHMARK(BM_EditorViewportLiveDeformation)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// The same frames drawn without being read back and painted: the renderer's share, apart
// from the window system.
void BM_EditorViewportDrawOnly(benchmark::State& run) {
  Scene& s = scene();
  int frame = 0;
  for (auto _ : run) {
    s.state.setContraction("zygomatic_major_left", float(frame++ % 20) / 20.0f);
    s.viewport->drawFrame(false);
  }
  run.counters["fps"] = benchmark::Counter(double(run.iterations()), benchmark::Counter::kIsRate);
  run.counters["width"] = s.viewport->width();
  run.counters["height"] = s.viewport->height();
}
BENCHMARK(BM_EditorViewportDrawOnly)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// The picture drawn once the scene is still: 4× multisampled and resolved.
void BM_EditorViewportSettledFrame(benchmark::State& run) {
  Scene& s = scene();
  for (auto _ : run) s.viewport->drawFrame(true);
  run.counters["fps"] = benchmark::Counter(double(run.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EditorViewportSettledFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_EditorPick(benchmark::State& run) {
  Scene& s = scene();
  std::mt19937 random(7);
  // Points over the middle of the view, where the face is in the face preset.
  std::uniform_real_distribution<double> x(0.3 * s.viewport->width(), 0.7 * s.viewport->width());
  std::uniform_real_distribution<double> y(0.2 * s.viewport->height(), 0.8 * s.viewport->height());
  std::size_t hits = 0;
  for (auto _ : run) {
    const auto hit = s.viewport->pick(QPointF(x(random), y(random)));
    hits += hit.has_value();
    benchmark::DoNotOptimize(hit);
  }
  run.counters["hit_ratio"] = double(hits) / double(run.iterations());
}
BENCHMARK(BM_EditorPick)->Unit(benchmark::kMicrosecond);

void BM_EditorRebindAfterEdit(benchmark::State& run) {
  Scene& s = scene();
  face::LinearMuscleSpec spec = *s.document->findLinear("zygomatic_major_left");
  const float k = spec.muscle.elasticity;
  int i = 0;
  for (auto _ : run) {
    spec.muscle.elasticity = k * (1.0f + 0.01f * float(i++ % 7));
    s.document->replaceLinear(spec.muscle.name, spec);  // what one drag step costs, minus the draw
  }
}
BENCHMARK(BM_EditorRebindAfterEdit)->Unit(benchmark::kMillisecond);

// The preview's budgets (issue 12): a frame of a spliced performance ≤ 33 ms including its
// drawing, and ≤ 100 ms from a typed sentence of 20 words to its first frame (and sound). A
// unit database of the sample's authored gestures is made for it in a temporary folder.
const char* kTwentyWords = "Hello, and welcome! Here is the form you need: fill it in, sign it, and give it back to me.";

std::filesystem::path gestureDatabase() {
  static const std::filesystem::path file = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("avatara-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto path = dir / "gestures.db";
    Scene& s = scene();
    auto db = motiondb::Database::create(path, "makehuman", s.document->avatar().rig()->skeleton, s.document->avatar().jointMaps());
    if (!db) qFatal("%s", db.error().message.c_str());
    for (const auto& entry : std::filesystem::directory_iterator(AVATARA_SOURCE_DIR "/samples/motions")) {
      if (entry.path().extension() != ".xml") continue;
      auto clip = motiondb::authoredClip(*db, entry.path());
      if (!clip || !db->importClip(*clip)) qFatal("cannot import %s", entry.path().c_str());
    }
    return path;
  }();
  return file;
}

// Speaks and waits for the finished performance, as the preview dock does.
bool perform(editor::PerformancePreview& preview, const char* text) {
  Scene& s = scene();
  pipeline::ScheduleRequest request;
  request.text = text;
  preview.reset();
  preview.start(s.document->avatar(), s.document->face(), request);
  return QTest::qWaitFor([&] { return preview.player() != nullptr; }, 60000);
}

void BM_EditorPreviewFrame(benchmark::State& run) {
  Scene& s = scene();
  s.viewport->resize(960, 540);
  editor::PerformancePreview preview;
  preview.setMotionDatabase(gestureDatabase());
  if (!perform(preview, kTwentyWords) || !preview.player()->bodyLanguage()) return run.SkipWithError("no spliced performance");
  player::PerformancePlayer& player = *preview.player();
  model::AvatarFrame frame = model::restFrame(s.document->avatar());
  double t = player.begin();
  for (auto _ : run) {
    player.evaluate(t, frame);  // face, gestures, skinning
    s.viewport->showFrame(frame);
    s.viewport->repaint();  // drawn, read back, painted
    t += 1.0 / 30.0;
    if (t > player.end()) t = player.begin();
  }
  run.counters["fps"] = benchmark::Counter(double(run.iterations()), benchmark::Counter::kIsRate);
  run.counters["gestures"] = double(player.bodyLanguage()->splice.units.size());
  run.counters["width"] = s.viewport->width();
  run.counters["height"] = s.viewport->height();
  s.viewport->resize(1280, 720);
  s.viewport->refreshPose();
}
BENCHMARK(BM_EditorPreviewFrame)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// From Speak to the first frame on screen: the whole pipeline (espeak-ng synthesises the
// sentence before the schedule is compiled), the splice, then one frame drawn.
void BM_EditorPreviewFirstFrame(benchmark::State& run) {
  Scene& s = scene();
  editor::PerformancePreview preview;
  preview.setMotionDatabase(gestureDatabase());
  model::AvatarFrame frame = model::restFrame(s.document->avatar());
  std::size_t words = 0;
  for (auto _ : run) {
    if (!perform(preview, kTwentyWords)) return run.SkipWithError("the sentence was not scheduled");
    preview.player()->evaluate(preview.player()->begin(), frame);
    s.viewport->showFrame(frame);
    s.viewport->repaint();
    words = preview.schedule()->words.size();
  }
  run.counters["words"] = double(words);
  s.viewport->refreshPose();
}
BENCHMARK(BM_EditorPreviewFirstFrame)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  editor::prepareApplication();
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  scene().viewport.reset();
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("avatara-bench-" + std::to_string(::getpid())), ignored);
  return 0;
}
