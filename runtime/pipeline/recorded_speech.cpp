#include "runtime/pipeline/recorded_speech.h"

#include <algorithm>

#include "runtime/speech/viseme_track.h"

namespace avatara::pipeline {

Schedule recordedSpeechSchedule(const std::vector<RecognisedWord>& words, const std::vector<RecognisedPhone>& phones,
                                double duration, const speech::PhonemeMap& map, double framesPerSecond, double silence) {
  Schedule s;
  s.duration = duration;
  for (const RecognisedWord& w : words) s.words.push_back({w.text, w.start, w.end});
  // Each phoneme lasts until the next begins (viseme_track.h): silences become phonemes too.
  const std::string quiet = map.visemeOf("SIL") ? "SIL" : "_";
  std::vector<speech::PhonemeTiming> timings;
  double last = 0.0;
  for (const RecognisedPhone& p : phones) {
    if (p.start - last > silence || timings.empty()) timings.push_back({quiet, last});
    timings.push_back({p.phone, p.start});
    last = std::max(last, p.end);
  }
  if (last < duration) timings.push_back({quiet, last});
  speech::LipSyncOptions options;
  options.framesPerSecond = framesPerSecond;
  const speech::VisemeTrack track = speech::lipSync(timings, duration, map, options);
  s.visemes = track.segments;
  return s;
}

}  // namespace avatara::pipeline
