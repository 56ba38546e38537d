// Text to first frame: a 20-word English sentence through espeak-ng, lip-sync, and the muscle
// face evaluated at t = 0 (budget ≤ 50 ms, DESIGN.md); and synthesis alone, in sentences/s.
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "plugins/espeak/espeak_engine.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/avatar_evaluator.h"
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
    face::FaceBlend blend(face->rig, face->knowledge);
    for (const auto& [v, w] : track.weightsAt(0.0)) blend.addViseme(*face->knowledge.findViseme(v), w);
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

}  // namespace
