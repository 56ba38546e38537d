#include "plugins/espeak/espeak_engine.h"

#include <cstring>
#include <mutex>

#include <espeak-ng/speak_lib.h>

namespace avatara::plugins {

namespace {

std::mutex& espeakLock() {
  static std::mutex lock;
  return lock;
}

int engineRate = 0;

// The synthesis under way: the callback appends to it (espeak calls back on the thread that
// called espeak_Synth, in synchronous mode).
speech::Speech* current = nullptr;
const speech::EventSink* currentSink = nullptr;

int onSynth(short* wav, int count, espeak_EVENT* events) {
  if (!current) return 1;
  if (wav && count > 0) current->samples.insert(current->samples.end(), wav, wav + count);
  for (espeak_EVENT* e = events; e && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    speech::SpeechEvent event;
    event.sample = std::size_t(std::max(e->audio_position, 0)) * std::size_t(engineRate) / 1000;
    event.textPosition = e->text_position;
    event.textLength = e->length;
    switch (e->type) {
      case espeakEVENT_WORD: event.kind = speech::SpeechEventKind::Word; break;
      case espeakEVENT_PHONEME:
        event.kind = speech::SpeechEventKind::Phoneme;
        event.name = std::string(e->id.string, strnlen(e->id.string, sizeof e->id.string));
        break;
      case espeakEVENT_MARK:
        event.kind = speech::SpeechEventKind::Mark;
        if (e->id.name) event.name = e->id.name;
        break;
      case espeakEVENT_END: event.kind = speech::SpeechEventKind::SentenceEnd; break;
      default: continue;
    }
    if (currentSink && *currentSink) (*currentSink)(event);
    current->events.push_back(std::move(event));
  }
  return 0;
}

}  // namespace

int EspeakEngine::sampleRate() const { return engineRate; }

std::string EspeakEngine::voiceFor(const std::string& language) {
  // A variant after '+' ("en+f3", "zh+m2": espeak-ng's voice variants) stays with the voice.
  const std::size_t plus = language.find('+');
  const std::string base = language.substr(0, plus), variant = plus == std::string::npos ? "" : language.substr(plus);
  if (base == "zh" || base == "cmn" || base == "zh-pinyin" || base == "mandarin") return "cmn-latn-pinyin" + variant;
  return (base.empty() ? "en" : base) + variant;
}

Result<std::unique_ptr<EspeakEngine>> EspeakEngine::create() {
  std::lock_guard lock(espeakLock());
  if (engineRate == 0) {
    engineRate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_PHONEME_EVENTS);
    if (engineRate <= 0) {
      engineRate = 0;
      return Error{"cannot initialise libespeak-ng (is espeak-ng-data installed?)"};
    }
    espeak_SetSynthCallback(onSynth);
  }
  return std::unique_ptr<EspeakEngine>(new EspeakEngine());
}

Result<speech::Speech> EspeakEngine::synthesize(const speech::SpeechRequest& request, const speech::EventSink& sink) {
  std::lock_guard lock(espeakLock());
  const std::string voice = voiceFor(request.language);
  if (espeak_SetVoiceByName(voice.c_str()) != EE_OK)
    return Error{"espeak-ng has no voice '" + voice + "' for language '" + request.language + "'"};
  speech::Speech speech;
  speech.sampleRate = engineRate;
  current = &speech;
  currentSink = &sink;
  unsigned int flags = espeakCHARS_UTF8 | (request.ssml ? espeakSSML : 0u);
  const espeak_ERROR status =
      espeak_Synth(request.text.c_str(), request.text.size() + 1, 0, POS_CHARACTER, 0, flags, nullptr, nullptr);
  if (status == EE_OK) espeak_Synchronize();
  current = nullptr;
  currentSink = nullptr;
  if (status != EE_OK) return Error{"espeak-ng could not synthesise the text"};
  return speech;
}

}  // namespace avatara::plugins
