// avatara schedule: a script through the pipeline, out as the XML control protocol only.
#include <iostream>

#include "apps/avatara/command_line.h"
#include "apps/avatara/performance.h"
#include "apps/avatara/recorded_speech.h"
#include "plugins/espeak/espeak_engine.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/pipeline/schedule.h"

namespace avatara::cli {

namespace {

const CommandHelp kHelp = {
    "avatara schedule --avatar FILE (--text \"...\" [--lang en|zh] | --script FILE.xml) [--out FILE.xml]",
    "Runs the script through the pipeline and writes only the XML control protocol\n"
    "(docs/control-protocol.md)."};

}  // namespace

int runSchedule(const std::vector<std::string>& args) {
  std::vector<FlagSpec> kFlags = kPerformanceFlags;
  kFlags.push_back({"out", "FILE.xml", "where to write the control protocol (default: standard output)"});
  kFlags.push_back({"stream", "", "sentence by sentence, in bounded memory, for long scripts"});
  Flags flags;
  if (auto exit = parseCommand("schedule", args, kFlags, kHelp, flags)) return *exit;
  auto request = performanceRequest(flags);
  if (!request) return usageError("schedule", request.error().message);
  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("schedule", flags, avatar)) return *exit;
  auto engine = plugins::EspeakEngine::create();
  if (!engine) return fail("schedule", engine.error().message);
  request->recordings = recordingReader(*avatar);
  auto scheduler = pipeline::Scheduler::create(*avatar, **engine, *request);
  if (!scheduler) return fail("schedule", scheduler.error().message);

  pipeline::Schedule schedule;
  if (flags.has("stream")) {
    std::size_t done = 0;
    auto summary = (*scheduler)->stream([&](const pipeline::Job&, const pipeline::Schedule& sentence, double at) {
      schedule.append(sentence, at);
      if (++done % 100 == 0) std::cerr << "sentences scheduled: " << done << "\n";
      return success();
    });
    if (!summary) return fail("schedule", summary.error().message);
    printWarnings("schedule", summary->warnings);
    schedule.duration = summary->duration;
  } else {
    auto job = (*scheduler)->wait();
    if (!job) return fail("schedule", job.error().message);
    printWarnings("schedule", job->warnings);
    schedule = *job->schedule;
  }
  if (auto out = flags.get("out")) {
    if (auto written = pipeline::saveControlProtocol(schedule, *out); !written) return fail("schedule", written.error().message);
    std::cout << *out << "\n";
  } else {
    pugi::xml_document document;
    pipeline::writeControlProtocol(schedule, document);
    document.save(std::cout, "  ");
  }
  return kExitOk;
}

}  // namespace avatara::cli
