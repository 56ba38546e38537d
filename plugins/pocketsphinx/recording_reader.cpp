#include "plugins/pocketsphinx/recording_reader.h"

#include <chrono>
#include <map>
#include <mutex>

#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "plugins/pocketsphinx/transcript_aligner.h"
#include "runtime/speech/frame_classifier.h"
#include "runtime/speech/phoneme_map.h"

namespace avatara::plugins {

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

namespace {

// Without a transcript: every frame classified into its viseme.
Result<AlignedRecording> classified(const std::filesystem::path& file, const std::string& language, int rate,
                                    const RecordingKnowledge& knowledge) {
  auto model = knowledge.classifiers.find(language);
  if (model == knowledge.classifiers.end() || model->second.empty())
    return errorAt(knowledge.description, "no <viseme-classifier language=\"" + language + "\"> to lip-sync a recording " +
                                              (language == "en" ? "without its transcript" : "in this language") +
                                              " (make train; docs/recorded-speech.md)");
  const std::filesystem::path& modelFile = model->second;
  static std::mutex lock;
  static std::map<std::filesystem::path, speech::FrameClassifier> loaded;
  const speech::FrameClassifier* classifier = nullptr;
  {
    std::lock_guard<std::mutex> hold(lock);
    auto it = loaded.find(modelFile);
    if (it == loaded.end()) {
      AVATARA_TRY(read, speech::FrameClassifier::load(modelFile));
      it = loaded.emplace(modelFile, std::move(read)).first;
    }
    classifier = &it->second;
  }
  AVATARA_TRY(heard, decodeAudio(file, speech::kFeatureRate));
  AVATARA_TRY(played, decodeAudio(file, rate));
  AlignedRecording out;
  const auto begun = std::chrono::steady_clock::now();
  const auto segments = classifier->classify(heard.samples);
  out.alignSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
  out.utterance.schedule.duration = played.duration();
  for (const speech::ClassifiedSegment& s : segments) out.utterance.schedule.visemes.push_back({s.viseme, s.start, s.end, ""});
  out.utterance.audio = std::move(played);
  return out;
}

}  // namespace

Result<std::vector<speech::ScriptedViseme>> visemeScript(const std::string& transcript, const RecordingKnowledge& knowledge) {
  if (knowledge.arpabetMap.empty())
    return errorAt(knowledge.description, "no <phonemes language=\"en\" alphabet=\"arpabet\"> map for the recogniser's phones (docs/recorded-speech.md)");
  AVATARA_TRY(map, speech::loadPhonemeMap(knowledge.arpabetMap));
  return visemeScript(transcript, map);
}

Result<std::vector<speech::ScriptedViseme>> visemeScript(const std::string& transcript, const speech::PhonemeMap& arpabet) {
  AVATARA_TRY(aligner, sharedAligner());
  AVATARA_TRY(words, aligner->pronounce(transcript));
  std::vector<std::vector<int>> visemes;
  for (const auto& word : words) {
    visemes.emplace_back();
    for (const auto& phone : word)
      if (auto v = arpabet.visemeOf(phone)) visemes.back().push_back(*v);
  }
  return speech::scriptOf(visemes);
}

Result<AlignedRecording> alignRecording(const std::filesystem::path& file, const std::string& transcript, const std::string& language,
                                        int rate, double fps, const RecordingKnowledge& knowledge) {
  if (language != "en" && language != "zh") return Error{"recorded speech is lip-synced in English and Mandarin, not '" + language + "'"};
  // Mandarin has no aligner here (no Mandarin acoustic model in Debian): its frames are
  // classified, the transcript only gives the words.
  if (transcript.empty() || language == "zh") return classified(file, language, rate, knowledge);
  const std::filesystem::path& mapFile = knowledge.arpabetMap;
  if (mapFile.empty())
    return errorAt(knowledge.description, "no <phonemes language=\"" + language +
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
  explicit PluginRecordings(RecordingKnowledge knowledge) : knowledge_(std::move(knowledge)) {}
  Result<pipeline::RecordedUtterance> read(const std::filesystem::path& file, const std::string& transcript, const std::string& language,
                                           int sampleRate, double framesPerSecond) override {
    AVATARA_TRY(aligned, alignRecording(file, transcript, language, sampleRate, framesPerSecond, knowledge_));
    return std::move(aligned.utterance);
  }

 private:
  RecordingKnowledge knowledge_;
};

}  // namespace

std::shared_ptr<pipeline::RecordingReader> makeRecordingReader(RecordingKnowledge knowledge) {
  return std::make_shared<PluginRecordings>(std::move(knowledge));
}

}  // namespace avatara::plugins
