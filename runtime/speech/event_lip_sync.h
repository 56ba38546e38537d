// Event-based lip-sync (the paper's second scheduling mode): visemes are decided while the TTS
// speaks, from its phoneme events as they arrive, instead of from the finished timings. A
// segment is handed on once nothing later can change it — when four more phonemes have begun,
// since absorbing a too-short viseme only ever touches its neighbours — so the result equals
// the time-based track, only earlier.
#pragma once

#include <functional>
#include <vector>

#include "runtime/speech/viseme_track.h"

namespace avatara::speech {

class EventLipSync {
 public:
  using SegmentSink = std::function<void(const VisemeSegment&)>;
  EventLipSync(const PhonemeMap& map, LipSyncOptions options, SegmentSink sink);

  void onEvent(const SpeechEvent& event, int sampleRate);
  // The speech ended at `duration` seconds: hand on what is left.
  void finish(double duration);

  std::size_t emitted() const { return emitted_; }

 private:
  void emitSettled(double horizon, double duration, bool final);
  const PhonemeMap& map_;
  LipSyncOptions options_;
  SegmentSink sink_;
  std::vector<PhonemeTiming> phonemes_;
  std::size_t emitted_ = 0;
};

}  // namespace avatara::speech
