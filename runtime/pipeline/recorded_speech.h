// Recorded speech as a schedule: the words and phones a recogniser found in a recording, timed
// (plugins/pocketsphinx's transcript aligner), become the same control protocol a TTS sentence
// does — words, and visemes through the lip-sync (merging, short-viseme absorption, closures
// kept, Cohen–Massaro blending at play time) — so a recording plays, exports and renders as
// the avatar's own speech does.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/speech/tts_engine.h"

#include "runtime/pipeline/schedule.h"
#include "runtime/speech/phoneme_map.h"

namespace avatara::pipeline {

struct RecognisedWord {
  std::string text;
  double start = 0, end = 0;
};

struct RecognisedPhone {
  std::string phone;  // in the alphabet `map` is written in
  double start = 0, end = 0;
};

// Gaps between phones of more than `silence` seconds close the mouth (the map's SIL, or the
// neutral viseme). `duration` is the recording's length.
Schedule recordedSpeechSchedule(const std::vector<RecognisedWord>& words, const std::vector<RecognisedPhone>& phones,
                                double duration, const speech::PhonemeMap& map, double framesPerSecond = 30.0,
                                double silence = 0.04);

// A recording a script names (BML's <speech> with a prerecorded <description>), read and
// lip-synced from the speech's text. The runtime only declares it: an application that has the
// plugins (ffmpeg to decode, pocketsphinx to align) gives one to the pipeline
// (StageContext::recordings); without one, such speech is warned about and its text spoken.
struct RecordedUtterance {
  speech::Speech audio;  // at the rate asked for, mono
  Schedule schedule;     // its words and visemes, from its start
};

class RecordingReader {
 public:
  virtual ~RecordingReader() = default;
  virtual Result<RecordedUtterance> read(const std::filesystem::path& file, const std::string& transcript,
                                         const std::string& language, int sampleRate, double framesPerSecond) = 0;
};

}  // namespace avatara::pipeline
