// Long scripts stream: the script is cut into its sentences, each goes down the pipeline as its
// own job with only a few in flight at once, and each compiled sentence is handed on in order,
// its times shifted to follow the one before. Memory then depends on a sentence, not on the
// script's length (a 10,000-word script streams in the memory of one).
#pragma once

#include <functional>
#include <string>

#include "runtime/pipeline/pipeline.h"
#include "runtime/pipeline/schedule.h"

namespace avatara::pipeline {

// Called per sentence, in order, with its compiled schedule and the time it starts at.
using SentenceSink = std::function<Status(const Job& job, const Schedule& schedule, double startsAt)>;

struct StreamSummary {
  std::size_t sentences = 0;
  double duration = 0.0;
  std::vector<std::string> warnings;
};

Result<StreamSummary> streamScript(Pipeline& pipeline, const std::string& scriptText, const std::string& source,
                                   const SentenceSink& sink, std::size_t inFlight = 4);

}  // namespace avatara::pipeline
