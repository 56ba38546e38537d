#include "plugins/pocketsphinx/recording_reader.h"

#include <chrono>
#include <mutex>

#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "plugins/pocketsphinx/transcript_aligner.h"
#include "runtime/speech/phoneme_map.h"

namespace avatara::plugins {

namespace {

// The aligner, made once per process: the acoustic model takes a while to load. Words it lacks
// are pronounced by espeak-ng, as it would say them.
Result<TranscriptAligner*> sharedAligner() {
  static std::mutex lock;
  static std::unique_ptr<TranscriptAligner> aligner;
  std::lock_guard<std::mutex> hold(lock);
  if (aligner) return aligner.get();
  std::shared_ptr<EspeakEngine> espeak;
  if (auto engine = EspeakEngine::create()) espeak = std::move(engine).value();
  Pronouncer pronounce = [espeak](const std::string& word) {
    std::vector<std::string> mnemonics;
    if (!espeak) return mnemonics;
    if (auto said = espeak->synthesize({word, "en", false}))
      for (const auto& e : said->events)
        if (e.kind == speech::SpeechEventKind::Phoneme) mnemonics.push_back(e.name);
    return mnemonics;
  };
  AVATARA_TRY(made, TranscriptAligner::create(pronounce));
  aligner = std::move(made);
  return aligner.get();
}

}  // namespace

Result<AlignedRecording> alignRecording(const std::filesystem::path& file, const std::string& transcript, const std::string& language,
                                        int rate, double fps, const std::filesystem::path& mapFile, const std::string& description) {
  if (language != "en")
    return Error{"recorded speech is aligned in English only so far: Mandarin needs the frame classifier (issue 14), "
                 "which is not built yet"};
  if (transcript.empty())
    return Error{"the recording needs its transcript (--transcript, or the speech's text): without one it needs the frame "
                 "classifier (issue 14), which is not built yet"};
  if (mapFile.empty())
    return errorAt(description, "no <phonemes language=\"" + language +
                                    "\" alphabet=\"arpabet\"> map for the recogniser's phones (docs/recorded-speech.md)");
  AVATARA_TRY(map, speech::loadPhonemeMap(mapFile));
  AVATARA_TRY(heard, decodeAudio(file, 16000));
  AVATARA_TRY(played, decodeAudio(file, rate));
  AVATARA_TRY(aligner, sharedAligner());
  // One decoder for the process: alignments take turns (the pipeline's TTS stage and a tool's
  // own thread may both ask).
  static std::mutex turns;
  std::unique_lock<std::mutex> turn(turns);
  const auto begun = std::chrono::steady_clock::now();
  auto alignment = aligner->align(heard.samples, transcript);
  turn.unlock();
  if (!alignment) return errorAt(file.string(), alignment.error().message);
  AlignedRecording out;
  out.alignSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
  std::vector<pipeline::RecognisedWord> words;
  for (const auto& w : alignment->words) words.push_back({w.text, w.start, w.end});
  std::vector<pipeline::RecognisedPhone> phones;
  for (const auto& p : alignment->phones) phones.push_back({p.phone, p.start, p.end});
  out.phones = phones.size();
  out.utterance.schedule = pipeline::recordedSpeechSchedule(words, phones, played.duration(), map, fps);
  out.utterance.audio = std::move(played);
  return out;
}

namespace {

class PluginRecordings final : public pipeline::RecordingReader {
 public:
  PluginRecordings(std::filesystem::path map, std::string description) : map_(std::move(map)), description_(std::move(description)) {}
  Result<pipeline::RecordedUtterance> read(const std::filesystem::path& file, const std::string& transcript, const std::string& language,
                                           int sampleRate, double framesPerSecond) override {
    AVATARA_TRY(aligned, alignRecording(file, transcript, language, sampleRate, framesPerSecond, map_, description_));
    return std::move(aligned.utterance);
  }

 private:
  std::filesystem::path map_;
  std::string description_;
};

}  // namespace

std::shared_ptr<pipeline::RecordingReader> makeRecordingReader(std::filesystem::path arpabetMap, std::string description) {
  return std::make_shared<PluginRecordings>(std::move(arpabetMap), std::move(description));
}

}  // namespace avatara::plugins
