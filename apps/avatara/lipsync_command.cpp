// avatara lipsync: a recording and its transcript → the control protocol (words and visemes).
#include <iostream>

#include "apps/avatara/command_line.h"
#include "apps/avatara/recorded_speech.h"
#include "runtime/core/json_writer.h"
#include "runtime/model/avatar.h"
#include "runtime/pipeline/control_protocol.h"

namespace avatara::cli {

namespace {

const CommandHelp kHelp = {
    "avatara lipsync --avatar FILE --audio FILE [--transcript TEXT | --transcript-file FILE] [--lang en|zh]\n"
    "                       [--fps 30] [--out schedule.xml] [--json]",
    "Lip-syncs a recording and writes it as the XML control protocol (docs/control-protocol.md),\n"
    "as a TTS sentence's schedule is: aligned with its transcript (pocketsphinx, English), the\n"
    "words with their times and the 20 visemes; without a transcript, each 10 ms frame classified\n"
    "into its viseme (no words). docs/recorded-speech.md."};

}  // namespace

int runLipsync(const std::vector<std::string>& args) {
  std::vector<FlagSpec> kFlags = {{"avatar", "FILE", "avatar description (its <phonemes alphabet=\"arpabet\"> map)"},
                                  {"lang", "en|zh", "the recording's language (default en; Mandarin is classified frame by frame)"},
                                  {"fps", "N", "frames per second the visemes are kept visible at (default 30)"},
                                  {"out", "FILE.xml", "where to write the control protocol (default: standard output)"},
                                  {"json", "", "print a summary as JSON (words, phones, visemes, times)"}};
  kFlags.insert(kFlags.end(), kRecordedSpeechFlags.begin(), kRecordedSpeechFlags.end());
  Flags flags;
  if (auto exit = parseCommand("lipsync", args, kFlags, kHelp, flags)) return *exit;
  double fps = 30.0;
  if (!numberFlag(flags, "fps", 5.0, 120.0, fps)) return usageError("lipsync", "--fps must be 5..120");
  if (!flags.has("audio")) return usageError("lipsync", "--audio FILE is required");
  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("lipsync", flags, avatar)) return *exit;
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
