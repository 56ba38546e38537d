#include "runtime/speech/event_lip_sync.h"

namespace avatara::speech {

EventLipSync::EventLipSync(const PhonemeMap& map, LipSyncOptions options, SegmentSink sink)
    : map_(map), options_(options), sink_(std::move(sink)) {}

void EventLipSync::onEvent(const SpeechEvent& event, int sampleRate) {
  if (event.kind != SpeechEventKind::Phoneme || sampleRate <= 0) return;
  phonemes_.push_back({event.name, double(event.sample) / sampleRate});
  // Segments ending before the phoneme four back are settled: absorbing or stretching a short
  // viseme reaches only its neighbours, so later phonemes cannot change them.
  constexpr std::size_t kLookahead = 4;
  if (phonemes_.size() > kLookahead)
    emitSettled(phonemes_[phonemes_.size() - 1 - kLookahead].start, phonemes_.back().start, false);
}

void EventLipSync::finish(double duration) { emitSettled(duration, duration, true); }

void EventLipSync::emitSettled(double horizon, double duration, bool final) {
  const VisemeTrack track = lipSync(phonemes_, duration, map_, options_);
  std::size_t settled = 0;
  for (const VisemeSegment& s : track.segments)
    if (final || s.end <= horizon) ++settled;
    else break;
  for (std::size_t i = emitted_; i < settled && i < track.segments.size(); ++i) sink_(track.segments[i]);
  emitted_ = std::max(emitted_, settled);
}

}  // namespace avatara::speech
