// avatara lipsync: a recording and its transcript → the control protocol (words and visemes).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <span>

#include "apps/avatara/command_line.h"
#include "apps/avatara/recorded_speech.h"
#include "runtime/core/json_writer.h"
#include "runtime/model/avatar.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/speech/frame_classifier.h"
#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "plugins/pocketsphinx/recording_reader.h"
#include "runtime/speech/script_decoder.h"

namespace avatara::cli {

namespace {

const CommandHelp kHelp = {
    "avatara lipsync --avatar FILE --audio FILE [--transcript TEXT | --transcript-file FILE] [--lang en|zh]\n"
    "                       [--fps 30] [--out schedule.xml] [--json]\n"
    "avatara lipsync --avatar FILE --live [--audio FILE|-] [--lang en|zh] [--transcript TEXT | --transcript-file FILE]",
    "Lip-syncs a recording and writes it as the XML control protocol (docs/control-protocol.md),\n"
    "as a TTS sentence's schedule is: aligned with its transcript (pocketsphinx, English), the\n"
    "words with their times and the 20 visemes; without a transcript, each 10 ms frame classified\n"
    "into its viseme (no words). docs/recorded-speech.md.\n"
    "--live lip-syncs sound as it arrives: raw 16 kHz mono 16-bit PCM on standard input (--audio -,\n"
    "the default; e.g. arecord -t raw -f S16_LE -r 16000 -c 1 | avatara lipsync --live ...), or a\n"
    "file fed in 20 ms chunks. Each change of viseme is printed the moment it is decided, under\n"
    "200 ms behind the sound, as a JSON line {\"t\": seconds, \"viseme\": 1..20}; the last line says\n"
    "how far the decisions trailed the sound at worst. With a transcript (English) the frames are\n"
    "decoded against the visemes it says, in order: every b, p and m of it closes the lips."};

// Frame by frame as the sound comes (speech::LiveVisemes), each change of viseme printed as soon
// as it is decided.
int runLive(const Flags& flags, const model::Avatar& avatar) {
  const std::string language = flags.get("lang").value_or("en");
  const std::filesystem::path model = avatar.visemeClassifier(language);
  if (model.empty())
    return fail("lipsync", avatar.description.string() + ": no <viseme-classifier language=\"" + language + "\"> to lip-sync live");
  auto classifier = speech::FrameClassifier::load(model);
  if (!classifier) return fail("lipsync", classifier.error().message);
  auto transcript = transcriptOf(flags);
  if (!transcript) return fail("lipsync", transcript.error().message);
  std::optional<speech::LiveVisemes> decoding;
  if (!transcript->empty()) {
    if (language != "en") return usageError("lipsync", "--live with a transcript is English only: a Mandarin transcript is not yet decoded against its script (docs/recorded-speech.md)");
    auto script = plugins::visemeScript(*transcript, recordingKnowledge(avatar));
    if (!script) return fail("lipsync", script.error().message);
    decoding.emplace(*classifier, std::move(script).value());
  } else {
    decoding.emplace(*classifier);
  }
  speech::LiveVisemes& live = *decoding;
  std::size_t printed = 0;
  double worst = 0;
  auto report = [&] {
    const auto& segments = live.segments();
    // A segment's start is final once it is there; print each change once.
    for (; printed < segments.size(); ++printed) {
      char line[64];
      std::snprintf(line, sizeof line, "{\"t\": %.2f, \"viseme\": %d}\n", segments[printed].start, segments[printed].viseme);
      std::cout << line;
    }
    std::cout.flush();
  };
  constexpr std::size_t kChunk = 320;  // 20 ms
  const std::string audio = flags.get("audio").value_or("-");
  if (audio == "-") {
    std::vector<std::int16_t> chunk(kChunk);
    while (std::cin.read(reinterpret_cast<char*>(chunk.data()), std::streamsize(chunk.size() * sizeof(std::int16_t))) || std::cin.gcount() > 0) {
      live.push(std::span<const std::int16_t>(chunk.data(), std::size_t(std::cin.gcount()) / sizeof(std::int16_t)));
      worst = std::max(worst, live.heardSeconds() - live.decidedSeconds());
      report();
    }
  } else {
    auto heard = plugins::decodeAudio(audio, speech::kFeatureRate);
    if (!heard) return fail("lipsync", heard.error().message);
    const std::span<const std::int16_t> all(heard->samples);
    for (std::size_t at = 0; at < all.size(); at += kChunk) {
      live.push(all.subspan(at, std::min(kChunk, all.size() - at)));
      worst = std::max(worst, live.heardSeconds() - live.decidedSeconds());
      report();
    }
  }
  live.finish();
  report();
  char last[96];
  std::snprintf(last, sizeof last, "{\"end\": %.3f, \"worstLagMs\": %.0f}\n", live.heardSeconds(), 1e3 * worst);
  std::cout << last;
  return kExitOk;
}

}  // namespace

int runLipsync(const std::vector<std::string>& args) {
  std::vector<FlagSpec> kFlags = {{"avatar", "FILE", "avatar description (its <phonemes alphabet=\"arpabet\"> map)"},
                                  {"lang", "en|zh", "the recording's language (default en; Mandarin is classified frame by frame)"},
                                  {"fps", "N", "frames per second the visemes are kept visible at (default 30)"},
                                  {"out", "FILE.xml", "where to write the control protocol (default: standard output)"},
                                  {"json", "", "print a summary as JSON (words, phones, visemes, times)"},
                                  {"live", "", "lip-sync sound as it arrives (standard input or --audio), printing each viseme as decided"}};
  kFlags.insert(kFlags.end(), kRecordedSpeechFlags.begin(), kRecordedSpeechFlags.end());
  Flags flags;
  if (auto exit = parseCommand("lipsync", args, kFlags, kHelp, flags)) return *exit;
  double fps = 30.0;
  if (!numberFlag(flags, "fps", 5.0, 120.0, fps)) return usageError("lipsync", "--fps must be 5..120");
  if (!flags.has("audio") && !flags.has("live")) return usageError("lipsync", "--audio FILE is required");
  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("lipsync", flags, avatar)) return *exit;
  if (flags.has("live")) {
    if (flags.has("out")) return usageError("lipsync", "--live prints to standard output (no --out)");
    return runLive(flags, *avatar);
  }
  auto recorded = recordedSpeech(flags, *avatar, flags.get("lang").value_or("en"), fps);
  if (!recorded) return fail("lipsync", recorded.error().message);
  const pipeline::Schedule& s = *recorded->schedule;
  if (auto out = flags.get("out")) {
    if (auto written = pipeline::saveControlProtocol(s, *out); !written) return fail("lipsync", written.error().message);
  } else if (!flags.has("json")) {
    pugi::xml_document document;
    pipeline::writeControlProtocol(s, document);
    document.save(std::cout, "  ");
  }
  if (flags.has("json")) {
    JsonWriter json;
    json.beginObject().key("audio").value(*flags.get("audio")).key("duration").value(s.duration);
    json.key("words").value(recorded->words).key("phones").value(recorded->phones).key("visemes").value(s.visemes.size());
    json.key("realTimeFactor").value(s.duration > 0 ? recorded->alignSeconds / s.duration : 0.0);
    json.key("timeline").beginArray();
    for (const auto& w : s.words) json.beginObject().key("word").value(w.text).key("start").value(w.start).key("end").value(w.end).endObject();
    json.endArray();
    if (auto out = flags.get("out")) json.key("out").value(*out);
    std::cout << json.endObject().text() << "\n";
  } else if (auto out = flags.get("out")) {
    std::cout << *out << "\n";
  }
  return kExitOk;
}

}  // namespace avatara::cli
