#include "apps/avatara/recorded_speech.h"

#include <chrono>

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

Result<RecordedSpeech> recordedSpeech(const Flags& flags, const model::Avatar& avatar, const std::string& language, double fps) {
  const auto audioFile = flags.get("audio");
  if (!audioFile) return Error{"--audio FILE is required"};
  std::string transcript;
  if (auto text = flags.get("transcript")) transcript = *text;
  else if (auto file = flags.get("transcript-file")) {
    AVATARA_TRY(read, readFileBounded(*file, limits::kMaxTextBytes, "a transcript"));
    transcript = std::move(read);
  }
  if (language != "en")
    return Error{"recorded speech is aligned in English only so far: Mandarin needs the frame classifier (issue 14), "
                 "which is not built yet"};
  if (transcript.empty())
    return Error{"give --transcript or --transcript-file: without a transcript the recording needs the frame classifier "
                 "(issue 14), which is not built yet"};
  const std::filesystem::path mapFile = avatar.recognizerPhonemeMap(language);
  if (mapFile.empty())
    return errorAt(avatar.description.string(), "no <phonemes language=\"" + language +
                                                    "\" alphabet=\"arpabet\"> map for the recogniser's phones (docs/recorded-speech.md)");
  AVATARA_TRY(map, speech::loadPhonemeMap(mapFile));
  AVATARA_TRY(heard, plugins::decodeAudio(*audioFile, 16000));
  AVATARA_TRY(played, plugins::decodeAudio(*audioFile, 22050));
  // Words the dictionary lacks are pronounced by espeak-ng, as it would say them.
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
  AVATARA_TRY(aligner, plugins::TranscriptAligner::create(pronounce));
  const auto begun = std::chrono::steady_clock::now();
  auto alignment = aligner->align(heard.samples, transcript);
  if (!alignment) return errorAt(*audioFile, alignment.error().message);
  RecordedSpeech out;
  out.alignSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
  std::vector<pipeline::RecognisedWord> words;
  for (const auto& w : alignment->words) words.push_back({w.text, w.start, w.end});
  std::vector<pipeline::RecognisedPhone> phones;
  for (const auto& p : alignment->phones) phones.push_back({p.phone, p.start, p.end});
  out.words = words.size();
  out.phones = phones.size();
  out.schedule = std::make_shared<pipeline::Schedule>(pipeline::recordedSpeechSchedule(words, phones, played.duration(), map, fps));
  out.audio = std::make_shared<speech::Speech>(std::move(played));
  return out;
}

}  // namespace avatara::cli
