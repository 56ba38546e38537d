// Text-to-speech as the runtime sees it: audio in memory with the word, phoneme and mark events
// that scheduling needs, each at its sample position. The runtime declares the interface; the
// espeak-ng plugin implements it. TtsWorker runs an engine on a thread of its own, as the
// paper runs its TTS beside the scheduler, so the caller goes on while speech is synthesised.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "runtime/core/result.h"

namespace avatara::speech {

enum class SpeechEventKind { Word, Phoneme, Mark, SentenceEnd };

struct SpeechEvent {
  SpeechEventKind kind = SpeechEventKind::Word;
  std::size_t sample = 0;      // position in the audio
  int textPosition = 0;        // in the request's text, characters from its start (words)
  int textLength = 0;
  std::string name;            // the phoneme's mnemonic, or the mark's name
};

struct SpeechRequest {
  std::string text;            // plain text, or SSML when ssml is set
  std::string language = "en"; // "en", or "zh" (Mandarin, written in tone-numbered pinyin)
  bool ssml = false;
};

struct Speech {
  int sampleRate = 0;
  std::vector<std::int16_t> samples;
  std::vector<SpeechEvent> events;

  double duration() const { return sampleRate ? double(samples.size()) / sampleRate : 0.0; }
  double seconds(std::size_t sample) const { return sampleRate ? double(sample) / sampleRate : 0.0; }
};

// Called for every event the moment the engine produces it, while it is still speaking
// (event-based scheduling, paper 4.5); on the synthesising thread.
using EventSink = std::function<void(const SpeechEvent& event)>;

class TtsEngine {
 public:
  virtual ~TtsEngine() = default;
  virtual Result<Speech> synthesize(const SpeechRequest& request, const EventSink& sink) = 0;
  Result<Speech> synthesize(const SpeechRequest& request) { return synthesize(request, EventSink()); }
  virtual std::vector<std::string> languages() const = 0;
  // Samples per second of what synthesize() returns (events carry sample positions).
  virtual int sampleRate() const = 0;
};

// One thread that owns the engine; requests queue and are answered in order.
class TtsWorker {
 public:
  explicit TtsWorker(std::unique_ptr<TtsEngine> engine);
  ~TtsWorker();
  TtsWorker(const TtsWorker&) = delete;
  TtsWorker& operator=(const TtsWorker&) = delete;

  std::future<Result<Speech>> submit(SpeechRequest request);

 private:
  void run();
  std::unique_ptr<TtsEngine> engine_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<SpeechRequest, std::promise<Result<Speech>>>> queue_;
  bool stopping_ = false;
  std::thread thread_;
};

// The speech with `seconds` of silence before it: the sound as an animation that begins before
// the voice (a gesture's preparation) hears it.
Speech withLeadingSilence(const Speech& speech, double seconds);

// 16-bit mono PCM as a WAV file's bytes, and written to a file atomically.
std::string wavBytes(const Speech& speech);
Status writeWav(const Speech& speech, const std::string& file);

}  // namespace avatara::speech
