// Recordings lip-synced from their transcript, for the pipeline and the tools: the sound
// decoded by the ffmpeg plugin, aligned by the transcript aligner (one per process: the acoustic
// model takes a while to load; words it lacks pronounced by espeak-ng), made a schedule through
// the avatar's map of the recogniser's phones.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "runtime/pipeline/recorded_speech.h"

namespace avatara::plugins {

struct AlignedRecording {
  pipeline::RecordedUtterance utterance;
  std::size_t phones = 0;
  double alignSeconds = 0;  // the alignment alone
};

// `arpabetMap`: the avatar's <phonemes alphabet="arpabet"> (empty: an error naming
// `description`, the avatar file). English only; an empty transcript is an error that says why.
Result<AlignedRecording> alignRecording(const std::filesystem::path& audio, const std::string& transcript,
                                        const std::string& language, int sampleRate, double framesPerSecond,
                                        const std::filesystem::path& arpabetMap, const std::string& description);

// A pipeline::RecordingReader doing the same, for StageContext::recordings.
std::shared_ptr<pipeline::RecordingReader> makeRecordingReader(std::filesystem::path arpabetMap, std::string description);

}  // namespace avatara::plugins
