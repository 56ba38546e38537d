// What `say` and `schedule` share on the command line: the flags that name a script (or plain
// text) and how to schedule it, read into the runtime's ScheduleRequest.
#pragma once

#include <string>
#include <vector>

#include "apps/avatara/command_line.h"
#include "runtime/pipeline/scheduler.h"

namespace avatara::cli {

extern const std::vector<FlagSpec> kPerformanceFlags;
Result<pipeline::ScheduleRequest> performanceRequest(const Flags& flags);

// "avatara <command>: warning: ..." on stderr, one per line.
void printWarnings(const std::string& command, const std::vector<std::string>& warnings);

}  // namespace avatara::cli
