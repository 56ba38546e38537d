// What `lipsync` and `say --audio` share: a recording and its transcript on the command line,
// aligned by the pocketsphinx plugin, made a schedule (pipeline/recorded_speech.h).
#pragma once

#include <memory>
#include <vector>

#include "apps/avatara/command_line.h"
#include "plugins/pocketsphinx/recording_reader.h"
#include "runtime/fwd.h"
#include "runtime/pipeline/recorded_speech.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::cli {

extern const std::vector<FlagSpec> kRecordedSpeechFlags;  // --audio, --transcript, --transcript-file

struct RecordedSpeech {
  std::shared_ptr<const pipeline::Schedule> schedule;
  std::shared_ptr<const speech::Speech> audio;  // as it will be heard (22.05 kHz mono)
  std::size_t words = 0, phones = 0;
  double alignSeconds = 0;  // how long the alignment took, for --json
};

// The avatar's map of the aligner's phones and its frame classifiers.
plugins::RecordingKnowledge recordingKnowledge(const model::Avatar& avatar);

// What the pipeline reads a script's recordings with (BML's prerecorded speech), for the avatar.
std::shared_ptr<pipeline::RecordingReader> recordingReader(const model::Avatar& avatar);

// --transcript's text or --transcript-file's; empty without either. An error names the file.
Result<std::string> transcriptOf(const Flags& flags);

// An error names the file or the flag; `language` is --lang's.
Result<RecordedSpeech> recordedSpeech(const Flags& flags, const model::Avatar& avatar, const std::string& language, double fps);

}  // namespace avatara::cli
