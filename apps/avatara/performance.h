// What `say` and `schedule` share: running a script (or plain text) through the pipeline of
// XML transducers with the avatar's speech knowledge, into a control protocol and its audio.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "apps/avatara/command_line.h"
#include "runtime/pipeline/pipeline.h"

namespace avatara::cli {

struct PerformanceRequest {
  std::optional<std::string> text, script, config;
  std::string language = "en";
  double framesPerSecond = 30.0;
  bool eventBased = false;
};

class PerformanceBuilder {
 public:
  static Result<std::unique_ptr<PerformanceBuilder>> create(const model::Avatar& avatar, const PerformanceRequest& request);
  ~PerformanceBuilder();
  // Starts the job; the pipeline's threads work while the caller goes on.
  Status submit();
  // Waits for the control protocol; warnings are printed to stderr.
  Result<pipeline::Job> wait(const std::string& command);
  // Sentence by sentence (pipeline/streaming.h), gathering the control protocol into `into`.
  Status stream(pugi::xml_document& into);

 private:
  PerformanceBuilder() = default;
  PerformanceRequest request_;
  std::unique_ptr<speech::TtsEngine> engine_;
  std::unique_ptr<pipeline::Pipeline> pipeline_;
  std::optional<std::future<Result<pipeline::Job>>> pending_;
};

// Usage lines shared by the two commands.
extern const std::vector<FlagSpec> kPerformanceFlags;
Result<PerformanceRequest> performanceRequest(const Flags& flags);

}  // namespace avatara::cli
