// The editor's budgets (issue: ≥ 30 FPS at 1280×720 under Mesa's software renderer while a
// muscle deforms the face live; a pick ≤ 2 ms on the sample), measured on the real viewport
// widget: each frame of the first re-evaluates the face with a new contraction, refits the
// picking tree, uploads, draws (without multisampling, as the viewport does while the scene
// changes), reads the picture back and paints it with the gizmos into the window. The
// antialiased frame the viewport draws once the scene is still is measured on its own, and so
// is a drag step's rebinding of the face rig to the edited layout.
#include <benchmark/benchmark.h>

#include <random>

#include <QApplication>
#include <QTest>
#include <QUndoStack>

#include "editor/application.h"
#include "editor/document/avatar_document.h"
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
    QTest::qWaitFor([&] { return viewport->framesDrawn() >= 1; }, 20000);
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

}  // namespace

int main(int argc, char** argv) {
  editor::prepareApplication();
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  scene().viewport.reset();
  return 0;
}
