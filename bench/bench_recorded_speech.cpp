// Recorded speech aligned with its transcript (plugins/pocketsphinx): the real-time factor —
// seconds of alignment per second of sound, one core — on a real recording (alsa-utils'
// "Front left") and on a 20-word sentence espeak-ng speaks (issue 14's budget: ≤ 0.3).
#include <chrono>

#include <benchmark/benchmark.h>

#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "plugins/pocketsphinx/recording_reader.h"
#include "plugins/pocketsphinx/transcript_aligner.h"
#include "runtime/speech/frame_classifier.h"

namespace {

using namespace avatara;

void align(benchmark::State& state, const speech::Speech& heard, const std::string& transcript) {
  auto aligner = plugins::TranscriptAligner::create();
  if (!aligner) {
    state.SkipWithError(aligner.error().message.c_str());
    return;
  }
  double spent = 0.0;
  for (auto _ : state) {
    const auto begun = std::chrono::steady_clock::now();
    auto alignment = (*aligner)->align(heard.samples, transcript);
    spent += std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
    if (!alignment) {
      state.SkipWithError(alignment.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(alignment->phones.data());
  }
  state.counters["real_time_factor"] = spent / (double(state.iterations()) * heard.duration());
  state.counters["sound_s"] = heard.duration();
}

void BM_AlignRecording(benchmark::State& state) {
  auto heard = plugins::decodeAudio("/usr/share/sounds/alsa/Front_Left.wav", 16000);
  if (!heard) {
    state.SkipWithError(heard.error().message.c_str());
    return;
  }
  align(state, *heard, "Front left");
}
BENCHMARK(BM_AlignRecording)->Unit(benchmark::kMillisecond);

void BM_AlignSentence(benchmark::State& state) {
  const std::string sentence = "Good morning, welcome to the help desk, I can show you where the forms are and how to fill them.";
  auto engine = plugins::EspeakEngine::create();
  auto said = engine ? (*engine)->synthesize({sentence, "en", false}) : Result<speech::Speech>(engine.error());
  if (!said || !speech::writeWav(*said, "/tmp/avatara-bench-align.wav")) {
    state.SkipWithError("espeak-ng cannot speak the sentence");
    return;
  }
  auto heard = plugins::decodeAudio("/tmp/avatara-bench-align.wav", 16000);
  if (!heard) {
    state.SkipWithError(heard.error().message.c_str());
    return;
  }
  align(state, *heard, sentence);
}
BENCHMARK(BM_AlignSentence)->Unit(benchmark::kMillisecond);

// The same sentence without its transcript: features, the network and the Viterbi pass
// (issue 14's budget: ≥ 50x faster than real time, a factor ≤ 0.02).
void BM_ClassifyFrames(benchmark::State& state) {
  auto classifier = speech::FrameClassifier::load(AVATARA_SOURCE_DIR "/samples/speech/visemes_en.model");
  auto engine = plugins::EspeakEngine::create();
  if (!classifier || !engine) {
    state.SkipWithError("the classifier's model or espeak-ng is missing");
    return;
  }
  auto said = (*engine)->synthesize({"Good morning, welcome to the help desk, I can show you where the forms are and how to fill them.", "en", false});
  if (!said || !speech::writeWav(*said, "/tmp/avatara-bench-classify.wav")) return state.SkipWithError("espeak-ng cannot speak");
  auto heard = plugins::decodeAudio("/tmp/avatara-bench-classify.wav", 16000);
  if (!heard) return state.SkipWithError(heard.error().message.c_str());
  double spent = 0.0;
  for (auto _ : state) {
    const auto begun = std::chrono::steady_clock::now();
    auto segments = classifier->classify(heard->samples);
    spent += std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
    benchmark::DoNotOptimize(segments.data());
  }
  state.counters["real_time_factor"] = spent / (double(state.iterations()) * heard->duration());
}
BENCHMARK(BM_ClassifyFrames)->Unit(benchmark::kMillisecond);

constexpr const char* kLiveSentence = "Good morning, welcome to the help desk, I can show you where the forms are and how to fill them.";

// The live sentence said by espeak-ng and fed in 20 ms chunks, as a microphone would give it, to
// the speech::LiveVisemes `make` gives each iteration: the real-time factor, and how far the
// decided visemes trail the sound at worst (issue 14: ≤ 200 ms).
template <typename Make>
void feedLive(benchmark::State& state, const char* wav, const Make& make) {
  auto engine = plugins::EspeakEngine::create();
  if (!engine) return state.SkipWithError("espeak-ng is missing");
  auto said = (*engine)->synthesize({kLiveSentence, "en", false});
  if (!said || !speech::writeWav(*said, wav)) return state.SkipWithError("espeak-ng cannot speak");
  auto heard = plugins::decodeAudio(wav, 16000);
  if (!heard) return state.SkipWithError(heard.error().message.c_str());
  constexpr std::size_t kChunk = 320;  // 20 ms
  double spent = 0.0, worstLag = 0.0;
  for (auto _ : state) {
    const auto begun = std::chrono::steady_clock::now();
    speech::LiveVisemes live = make();
    const std::span<const std::int16_t> all(heard->samples);
    for (std::size_t at = 0; at < all.size(); at += kChunk) {
      live.push(all.subspan(at, std::min(kChunk, all.size() - at)));
      worstLag = std::max(worstLag, live.heardSeconds() - live.decidedSeconds());
    }
    live.finish();
    spent += std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
    benchmark::DoNotOptimize(live.segments().data());
  }
  state.counters["real_time_factor"] = spent / (double(state.iterations()) * heard->duration());
  state.counters["worst_lag_ms"] = 1e3 * worstLag;
}

// Live: the classifier choosing among all 20 visemes.
void BM_ClassifyLive(benchmark::State& state) {
  auto classifier = speech::FrameClassifier::load(AVATARA_SOURCE_DIR "/samples/speech/visemes_en.model");
  if (!classifier) return state.SkipWithError("the classifier's model is missing");
  feedLive(state, "/tmp/avatara-bench-live.wav", [&] { return speech::LiveVisemes(*classifier); });
}
BENCHMARK(BM_ClassifyLive)->Unit(benchmark::kMillisecond);

// Live with the script: decoded against the visemes the sentence says (its words'
// pronunciations from the aligner's dictionary, through the avatar's map of its phones).
void BM_ClassifyLiveScripted(benchmark::State& state) {
  auto classifier = speech::FrameClassifier::load(AVATARA_SOURCE_DIR "/samples/speech/visemes_en.model");
  if (!classifier) return state.SkipWithError("the classifier's model is missing");
  auto script = plugins::visemeScript(kLiveSentence, {AVATARA_SOURCE_DIR "/samples/speech/phonemes_en_arpabet.xml", {}, "bench"});
  if (!script) return state.SkipWithError(script.error().message.c_str());
  feedLive(state, "/tmp/avatara-bench-live-scripted.wav", [&] { return speech::LiveVisemes(*classifier, *script); });
}
BENCHMARK(BM_ClassifyLiveScripted)->Unit(benchmark::kMillisecond);

}  // namespace
