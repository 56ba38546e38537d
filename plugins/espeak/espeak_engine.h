// speech::TtsEngine through libespeak-ng: synthesis to memory with word, phoneme and SSML-mark
// events. English uses the "en" voice; Mandarin the "cmn-latn-pinyin" voice, which reads
// tone-numbered pinyin ("ni3 hao3") as Mandarin — the "cmn" and "zh" voices read Chinese text
// as English words and tone digits. libespeak-ng keeps global state, so every engine in the
// process shares one lock; put the engine in a TtsWorker to keep it off the caller's thread.
#pragma once

#include "runtime/speech/tts_engine.h"

namespace avatara::plugins {

class EspeakEngine final : public speech::TtsEngine {
 public:
  // Fails when libespeak-ng or its data cannot be initialised.
  static Result<std::unique_ptr<EspeakEngine>> create();

  using speech::TtsEngine::synthesize;
  Result<speech::Speech> synthesize(const speech::SpeechRequest& request, const speech::EventSink& sink) override;
  std::vector<std::string> languages() const override { return {"en", "zh"}; }
  int sampleRate() const override;

  // The espeak-ng voice a language is spoken with.
  static std::string voiceFor(const std::string& language);

 private:
  EspeakEngine() = default;
};

}  // namespace avatara::plugins
