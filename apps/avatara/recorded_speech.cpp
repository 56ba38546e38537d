#include "apps/avatara/recorded_speech.h"

#include <chrono>
#include <mutex>

#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "plugins/pocketsphinx/transcript_aligner.h"
#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/model/avatar.h"
#include "runtime/pipeline/recorded_speech.h"
#include "runtime/speech/phoneme_map.h"

namespace avatara::cli {

const std::vector<FlagSpec> kRecordedSpeechFlags = {
    {"audio", "FILE", "a recording to lip-sync: WAV, FLAC, MP3, OGG..., any rate and channels (read through ffmpeg)"},
    {"transcript", "TEXT", "what the recording says (English), for the aligner"},
    {"transcript-file", "FILE", "the same from a text file"},
};

namespace {

// The aligner, made once per process: the acoustic model takes a while to load. Words it lacks
// are pronounced by espeak-ng, as it would say them.
Result<plugins::TranscriptAligner*> sharedAligner() {
  static std::mutex lock;
  static std::unique_ptr<plugins::TranscriptAligner> aligner;
  std::lock_guard<std::mutex> hold(lock);
  if (aligner) return aligner.get();
  std::shared_ptr<plugins::EspeakEngine> espeak;
  if (auto engine = plugins::EspeakEngine::create()) espeak = std::move(engine).value();
  plugins::Pronouncer pronounce = [espeak](const std::string& word) {
    std::vector<std::string> mnemonics;
    if (!espeak) return mnemonics;
    if (auto said = espeak->synthesize({word, "en", false}))
      for (const auto& e : said->events)
        if (e.kind == speech::SpeechEventKind::Phoneme) mnemonics.push_back(e.name);
    return mnemonics;
  };
  AVATARA_TRY(made, plugins::TranscriptAligner::create(pronounce));
  aligner = std::move(made);
  return aligner.get();
}

struct Aligned {
  pipeline::RecordedUtterance utterance;
  std::size_t phones = 0;
  double seconds = 0;
};

Result<Aligned> align(const std::filesystem::path& file, const std::string& transcript, const std::string& language, int rate,
                      double fps, const std::filesystem::path& mapFile, const std::string& description) {
  if (language != "en")
    return Error{"recorded speech is aligned in English only so far: Mandarin needs the frame classifier (issue 14), "
                 "which is not built yet"};
  if (transcript.empty())
    return Error{"give --transcript or --transcript-file: without a transcript the recording needs the frame classifier "
                 "(issue 14), which is not built yet"};
  if (mapFile.empty())
    return errorAt(description, "no <phonemes language=\"" + language +
                                    "\" alphabet=\"arpabet\"> map for the recogniser's phones (docs/recorded-speech.md)");
  AVATARA_TRY(map, speech::loadPhonemeMap(mapFile));
  AVATARA_TRY(heard, plugins::decodeAudio(file, 16000));
  AVATARA_TRY(played, plugins::decodeAudio(file, rate));
  AVATARA_TRY(aligner, sharedAligner());
  const auto begun = std::chrono::steady_clock::now();
  auto alignment = aligner->align(heard.samples, transcript);
  if (!alignment) return errorAt(file.string(), alignment.error().message);
  Aligned out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
  std::vector<pipeline::RecognisedWord> words;
  for (const auto& w : alignment->words) words.push_back({w.text, w.start, w.end});
  std::vector<pipeline::RecognisedPhone> phones;
  for (const auto& p : alignment->phones) phones.push_back({p.phone, p.start, p.end});
  out.phones = phones.size();
  out.utterance.schedule = pipeline::recordedSpeechSchedule(words, phones, played.duration(), map, fps);
  out.utterance.audio = std::move(played);
  return out;
}

class PluginRecordings final : public pipeline::RecordingReader {
 public:
  PluginRecordings(std::filesystem::path map, std::string description) : map_(std::move(map)), description_(std::move(description)) {}
  Result<pipeline::RecordedUtterance> read(const std::filesystem::path& file, const std::string& transcript, const std::string& language,
                                           int sampleRate, double framesPerSecond) override {
    AVATARA_TRY(aligned, align(file, transcript, language, sampleRate, framesPerSecond, map_, description_));
    return std::move(aligned.utterance);
  }

 private:
  std::filesystem::path map_;
  std::string description_;
};

}  // namespace

std::shared_ptr<pipeline::RecordingReader> recordingReader(const model::Avatar& avatar) {
  return std::make_shared<PluginRecordings>(avatar.recognizerPhonemeMap("en"), avatar.description.string());
}

Result<RecordedSpeech> recordedSpeech(const Flags& flags, const model::Avatar& avatar, const std::string& language, double fps) {
  const auto audioFile = flags.get("audio");
  if (!audioFile) return Error{"--audio FILE is required"};
  std::string transcript;
  if (auto text = flags.get("transcript")) transcript = *text;
  else if (auto file = flags.get("transcript-file")) {
    AVATARA_TRY(read, readFileBounded(*file, limits::kMaxTextBytes, "a transcript"));
    transcript = std::move(read);
  }
  AVATARA_TRY(aligned, align(*audioFile, transcript, language, 22050, fps, avatar.recognizerPhonemeMap(language), avatar.description.string()));
  RecordedSpeech out;
  out.alignSeconds = aligned.seconds;
  out.words = aligned.utterance.schedule.words.size();
  out.phones = aligned.phones;
  out.schedule = std::make_shared<pipeline::Schedule>(std::move(aligned.utterance.schedule));
  out.audio = std::make_shared<speech::Speech>(std::move(aligned.utterance.audio));
  return out;
}

}  // namespace avatara::cli
