#include "apps/avatara/recorded_speech.h"


#include "plugins/pocketsphinx/recording_reader.h"
#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/model/avatar.h"

namespace avatara::cli {

const std::vector<FlagSpec> kRecordedSpeechFlags = {
    {"audio", "FILE", "a recording to lip-sync: WAV, FLAC, MP3, OGG..., any rate and channels (read through ffmpeg)"},
    {"transcript", "TEXT", "what the recording says (English), for the aligner; without it each frame is classified into its viseme"},
    {"transcript-file", "FILE", "the same from a text file"},
};

plugins::RecordingKnowledge recordingKnowledge(const model::Avatar& avatar) {
  return {avatar.recognizerPhonemeMap("en"), {{"en", avatar.visemeClassifier("en")}, {"zh", avatar.visemeClassifier("zh")}},
          avatar.description.string()};
}

std::shared_ptr<pipeline::RecordingReader> recordingReader(const model::Avatar& avatar) {
  return plugins::makeRecordingReader(recordingKnowledge(avatar));
}

Result<std::string> transcriptOf(const Flags& flags) {
  if (auto text = flags.get("transcript")) return *text;
  if (auto file = flags.get("transcript-file")) return readFileBounded(*file, limits::kMaxTextBytes, "a transcript");
  return std::string();
}

Result<RecordedSpeech> recordedSpeech(const Flags& flags, const model::Avatar& avatar, const std::string& language, double fps) {
  const auto audioFile = flags.get("audio");
  if (!audioFile) return Error{"--audio FILE is required"};
  AVATARA_TRY(transcript, transcriptOf(flags));
  AVATARA_TRY(aligned, plugins::alignRecording(*audioFile, transcript, language, 22050, fps, recordingKnowledge(avatar)));
  RecordedSpeech out;
  out.alignSeconds = aligned.alignSeconds;
  out.words = aligned.utterance.schedule.words.size();
  out.phones = aligned.phones;
  out.schedule = std::make_shared<pipeline::Schedule>(std::move(aligned.utterance.schedule));
  out.audio = std::make_shared<speech::Speech>(std::move(aligned.utterance.audio));
  return out;
}

}  // namespace avatara::cli
