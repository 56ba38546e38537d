// Recordings lip-synced, for the pipeline and the tools: the sound decoded by the ffmpeg
// plugin, aligned with its transcript by the transcript aligner (one per process: the acoustic
// model takes a while to load; words it lacks pronounced by espeak-ng) and made a schedule
// through the avatar's map of the recogniser's phones — or, without a transcript, its frames
// classified into visemes (speech/frame_classifier.h).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "runtime/pipeline/recorded_speech.h"
#include "runtime/speech/phoneme_map.h"
#include "runtime/speech/script_decoder.h"

namespace avatara::plugins {

struct AlignedRecording {
  pipeline::RecordedUtterance utterance;
  std::size_t phones = 0;
  double alignSeconds = 0;  // the alignment alone
};

// What an avatar lip-syncs recordings with: its <phonemes alphabet="arpabet"> map for the
// aligner's phones, its <viseme-classifier> for recordings without a transcript, and its file
// for messages.
struct RecordingKnowledge {
  std::filesystem::path arpabetMap;                                // English
  std::map<std::string, std::filesystem::path> classifiers;        // language → model
  std::string description;
};

// English with a transcript: aligned. Without one, or in Mandarin (no Mandarin aligner in
// Debian): the frame classifier's visemes, and no word times.
Result<AlignedRecording> alignRecording(const std::filesystem::path& audio, const std::string& transcript,
                                        const std::string& language, int sampleRate, double framesPerSecond,
                                        const RecordingKnowledge& knowledge);

// A pipeline::RecordingReader doing the same, for StageContext::recordings.
std::shared_ptr<pipeline::RecordingReader> makeRecordingReader(RecordingKnowledge knowledge);

// An English transcript as the visemes it says, word by word, for lip-syncing the voice live
// against it (speech::LiveVisemes with a script): the aligner's pronunciations through the
// avatar's map of its phones. An error names the word without a pronunciation, or the map.
Result<std::vector<speech::ScriptedViseme>> visemeScript(const std::string& transcript, const RecordingKnowledge& knowledge);
// The same through a map already loaded.
Result<std::vector<speech::ScriptedViseme>> visemeScript(const std::string& transcript, const speech::PhonemeMap& arpabet);

class TranscriptAligner;
// The English aligner, made once per process (loading the acoustic model takes a while) and
// shared; words its dictionary lacks are pronounced by espeak-ng. One caller at a time.
Result<TranscriptAligner*> sharedAligner();

}  // namespace avatara::plugins
