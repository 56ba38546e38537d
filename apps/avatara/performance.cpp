#include "apps/avatara/performance.h"

#include <iostream>

#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "motiondb/schema.h"
#include "runtime/core/number.h"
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
    {"strict", "", "fail, listing them, if anything in the script is not realised (every warning of the parse and compile stages)"},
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
  r.strict = flags.has("strict");
  if (!numberFlag(flags, "fps", 5.0, 120.0, r.framesPerSecond)) return Error{"--fps must be 5..120"};
  // Without OpenCC simplified characters the reading dictionary lacks go unread; the parse
  // stage names each, so this is a warning, not a failure.
  r.gestureFunctions = motiondb::seededFunctionNames();
  auto scripts = plugins::OpenccScripts::create();
  if (scripts) r.chineseScripts = *scripts;
  else std::cerr << "avatara: warning: " << scripts.error().message << "\n";
  return r;
}

const std::vector<FlagSpec> kPlayingFlags = {
    {"motion-db", "FILE", "a motion database (avatara db) to gesture from: the schedule's gestures are spliced onto the body (default: the one an .avatara package holds)"},
    {"no-blinks", "", "do not blink (the avatar blinks about 17 times a minute otherwise)"},
    {"still", "", "no eye movements, accents, breathing or sway of their own (the script's behaviours only)"},
    {"seed", "N", "another seed for the blinks, eye movements and accents (default 1; the same seed, the same performance)"},
    {"blink-seed", "N", "the same as --seed (kept for scripts that use it)"},
};

Result<player::PerformanceOptions> playingOptions(const Flags& flags, double audioDuration) {
  player::PerformanceOptions options{.audioDuration = audioDuration, .blinks = !flags.has("no-blinks"), .life = !flags.has("still")};
  for (const char* name : {"blink-seed", "seed"})
    if (auto seed = flags.get(name))
      if (!parseNumber(*seed, options.seed)) return Error{std::string("--") + name + " takes a whole number, got '" + *seed + "'"};
  return options;
}

std::optional<int> spliceGestures(const std::string& command, const Flags& flags, const model::Avatar& avatar,
                                  player::PerformancePlayer& performance) {
  const auto db = motionDatabaseFlag(flags, avatar);
  if (!db) return std::nullopt;
  auto database = motiondb::Database::open(*db);
  if (!database) return fail(command, database.error().message);
  auto library = motiondb::DatabaseUnitLibrary::load(*database);
  if (!library) return fail(command, library.error().message);
  auto realised = performance.realiseGestures(**library);
  if (!realised) return fail(command, realised.error().message);
  for (const std::string& function : (*realised)->skipped)
    std::cerr << "avatara " << command << ": warning: " << *db << " has no unit for '" << function << "'; that gesture is left out\n";
  return std::nullopt;
}

void printWarnings(const std::string& command, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "avatara " << command << ": warning: " << w << "\n";
}

}  // namespace avatara::cli
