// What `say`, `schedule` and `export --text` share on the command line: the flags that name a
// script (or plain text) and how to schedule it, read into the runtime's ScheduleRequest, and
// those that say how it is played.
#pragma once

#include <string>
#include <vector>

#include "apps/avatara/command_line.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/player/performance_player.h"

namespace avatara::cli {

extern const std::vector<FlagSpec> kPerformanceFlags;
Result<pipeline::ScheduleRequest> performanceRequest(const Flags& flags);

// The flags that shape how the avatar plays a schedule on its own: --still, --no-blinks, --seed
// (and --blink-seed, the same), and --motion-db to gesture from.
extern const std::vector<FlagSpec> kPlayingFlags;
// The player's options from those flags; a bad --seed is a usage error of `command`.
Result<player::PerformanceOptions> playingOptions(const Flags& flags, double audioDuration);
// Splices the schedule's gestures from the motion database (--motion-db, or the one an .avatara
// package carries) onto `performance`, warning of each function it has no unit for. Nothing
// when there is no database; the exit code on failure.
std::optional<int> spliceGestures(const std::string& command, const Flags& flags, const model::Avatar& avatar,
                                  player::PerformancePlayer& performance);

// "avatara <command>: warning: ..." on stderr, one per line.
void printWarnings(const std::string& command, const std::vector<std::string>& warnings);

}  // namespace avatara::cli
