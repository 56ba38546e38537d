#include "apps/avatara/performance.h"

#include <iostream>

#include "motiondb/schema.h"
#include "plugins/opencc/opencc_scripts.h"

namespace avatara::cli {

const std::vector<FlagSpec> kPerformanceFlags = {
    {"avatar", "FILE", "avatar description (its <phonemes> maps and <behaviour-rules>)"},
    {"text", "TEXT", "plain text to say (Mandarin in tone-numbered pinyin: \"ni3 hao3\")"},
    {"lang", "en|zh", "language of --text (default en)"},
    {"script", "FILE.xml", "an XML-tagged script or BML 1.0 (docs/script.md)"},
    {"config", "FILE.xml", "a pipeline configuration (default: parse, recommend, tts, lipsync, compile)"},
    {"fps", "N", "frames per second (default 30)"},
    {"mode", "time|event", "scheduling: from the finished timings, or from the TTS's events as it speaks"},
};

Result<pipeline::ScheduleRequest> performanceRequest(const Flags& flags) {
  pipeline::ScheduleRequest r;
  r.text = flags.get("text");
  if (auto script = flags.get("script")) r.script = *script;
  if (auto config = flags.get("config")) r.config = *config;
  if (bool(r.text) == bool(r.script)) return Error{"give exactly one of --text or --script"};
  r.language = flags.get("lang").value_or("en");
  if (r.language != "en" && r.language != "zh") return Error{"--lang must be en or zh"};
  const std::string mode = flags.get("mode").value_or("time");
  if (mode != "time" && mode != "event") return Error{"--mode must be time or event"};
  r.eventBased = mode == "event";
  if (!numberFlag(flags, "fps", 5.0, 120.0, r.framesPerSecond)) return Error{"--fps must be 5..120"};
  // Without OpenCC simplified characters the reading dictionary lacks go unread; the parse
  // stage names each, so this is a warning, not a failure.
  r.gestureFunctions = motiondb::seededFunctionNames();
  auto scripts = plugins::OpenccScripts::create();
  if (scripts) r.chineseScripts = *scripts;
  else std::cerr << "avatara: warning: " << scripts.error().message << "\n";
  return r;
}

void printWarnings(const std::string& command, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "avatara " << command << ": warning: " << w << "\n";
}

}  // namespace avatara::cli
