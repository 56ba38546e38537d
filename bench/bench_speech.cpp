// Text to first frame: a 20-word English sentence through espeak-ng, lip-sync, and the muscle
// face evaluated at t = 0 (budget ≤ 50 ms, DESIGN.md); and synthesis alone, in sentences/s.
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "plugins/espeak/espeak_engine.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/avatar_evaluator.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/stages.h"
#include "runtime/player/schedule_player.h"
#include "runtime/speech/viseme_track.h"

namespace {

using namespace avatara;

const char* const kSentence =
    "Good morning, welcome to the help desk, I can show you where the forms are and how to fill them.";

void BM_TextToFirstFrame(benchmark::State& state) {
  const model::Avatar& avatar = bench::sampleAvatar();
  auto engine = plugins::EspeakEngine::create();
  auto face = face::loadFaceModel(avatar);
  auto map = speech::loadPhonemeMap(avatar.phonemeMap("en"));
  if (!engine || !face || !map) {
    state.SkipWithError("espeak-ng, the face or the phoneme map is missing");
    return;
  }
  player::AvatarEvaluator evaluator(avatar, &face->rig);
  model::AvatarFrame frame = model::restFrame(avatar);
  for (auto _ : state) {
    auto spoken = (*engine)->synthesize({kSentence, "en", false});
    const auto track = speech::lipSync(*spoken, *map);
    face::FaceBlend blend(face->rig, face->bound);
    for (const auto& [v, w] : track.weightsAt(0.0)) blend.addViseme(*face->bound.viseme(v), w);
    const face::FacePose pose = blend.pose();
    evaluator.evaluate(&pose, {}, frame);
    benchmark::DoNotOptimize(frame.meshes[0].positions.data());
  }
  state.counters["words"] = 20;
}
BENCHMARK(BM_TextToFirstFrame)->Unit(benchmark::kMillisecond);

void BM_SynthesisSentencesPerSecond(benchmark::State& state) {
  auto engine = plugins::EspeakEngine::create();
  for (auto _ : state) {
    auto spoken = (*engine)->synthesize({kSentence, "en", false});
    benchmark::DoNotOptimize(spoken->samples.data());
  }
  state.counters["sentences_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SynthesisSentencesPerSecond)->Unit(benchmark::kMillisecond);

// The same sentence through the whole pipeline of XML transducers (parse, recommend, tts,
// lipsync, compile, each in its own thread), then the player's first frame.
void BM_ScriptToFirstFrameThroughPipeline(benchmark::State& state) {
  const model::Avatar& avatar = bench::sampleAvatar();
  auto engine = plugins::EspeakEngine::create();
  auto face = face::loadFaceModel(avatar);
  pipeline::StageContext context;
  context.tts = engine->get();
  context.phonemeMaps = avatar.phonemeMaps();
  context.behaviourRules = avatar.behaviourRules();
  auto p = pipeline::Pipeline::standard(pipeline::StageRegistry::withBuiltins(), context);
  if (!p || !face) {
    state.SkipWithError("cannot build the pipeline");
    return;
  }
  player::AvatarEvaluator evaluator(avatar, &face->rig);
  model::AvatarFrame frame = model::restFrame(avatar);
  for (auto _ : state) {
    auto job = (*p)->submit(pipeline::textJob(kSentence, "en")).get();
    player::SchedulePlayer performer(*job->schedule, &*face, avatar.rig());
    const face::FacePose pose = performer.facePose(0.0);
    evaluator.evaluate(&pose, {}, frame);
    benchmark::DoNotOptimize(frame.meshes[0].positions.data());
  }
}
BENCHMARK(BM_ScriptToFirstFrameThroughPipeline)->Unit(benchmark::kMillisecond)->UseRealTime();

// Throughput: many sentences in flight at once, the stages overlapping.
void BM_PipelineThroughput(benchmark::State& state) {
  const model::Avatar& avatar = bench::sampleAvatar();
  auto engine = plugins::EspeakEngine::create();
  pipeline::StageContext context;
  context.tts = engine->get();
  context.phonemeMaps = avatar.phonemeMaps();
  context.behaviourRules = avatar.behaviourRules();
  auto p = pipeline::Pipeline::standard(pipeline::StageRegistry::withBuiltins(), context);
  constexpr int kBatch = 16;
  for (auto _ : state) {
    std::vector<std::future<Result<pipeline::Job>>> jobs;
    for (int i = 0; i < kBatch; ++i) jobs.push_back((*p)->submit(pipeline::textJob(kSentence, "en")));
    for (auto& j : jobs) benchmark::DoNotOptimize(j.get());
  }
  state.counters["sentences_per_s"] = benchmark::Counter(double(state.iterations()) * kBatch, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PipelineThroughput)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
