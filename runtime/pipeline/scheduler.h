// From a script (or plain text) to a schedule and its audio, for one avatar: the pipeline of
// XML transducers built with the avatar's speech knowledge (phoneme maps, behaviour rules,
// reading dictionaries) and a TTS engine the caller owns. The `avatara` command, the editor's
// preview and the exporters all schedule through this.
#pragma once

#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "runtime/pipeline/pipeline.h"
#include "runtime/pipeline/streaming.h"
#include "runtime/fwd.h"

namespace avatara::pipeline {

struct ScheduleRequest {
  std::optional<std::string> text;             // plain text in `language`
  std::optional<std::filesystem::path> script;  // or an XML-tagged script / BML file
  std::string language = "en";
  std::optional<std::filesystem::path> config;  // a pipeline configuration; the standard one otherwise
  double framesPerSecond = 30.0;
  bool eventBased = false;  // visemes from the TTS's events as it speaks
  // Simplified ↔ traditional Chinese for reading Chinese characters (plugins::OpenccScripts).
  std::shared_ptr<const speech::ScriptConverter> chineseScripts;
  // The gesture functions a script may name (motiondb's taxonomy); empty: not checked.
  std::vector<std::string> gestureFunctions;
  // Anything not realised (every warning) is an error that lists them all.
  bool strict = false;
  // Reads recordings the script names (pipeline/recorded_speech.h); null: not played.
  std::shared_ptr<RecordingReader> recordings;
};

// The stages' surroundings taken from the avatar description.
StageContext stageContextFor(const model::Avatar& avatar, speech::TtsEngine* tts, double framesPerSecond, bool eventBased);

class Scheduler {
 public:
  static Result<std::unique_ptr<Scheduler>> create(const model::Avatar& avatar, speech::TtsEngine& tts,
                                                   const ScheduleRequest& request,
                                                   const StageRegistry& registry = StageRegistry::withBuiltins());
  ~Scheduler();

  // Starts the job; the pipeline's threads work while the caller goes on (loads a renderer).
  Status submit();
  // The finished job: its schedule, audio and warnings. An error if the script was bad or the
  // configuration has no compile stage.
  Result<Job> wait();
  // Sentence by sentence in bounded memory (streaming.h).
  Result<StreamSummary> stream(const SentenceSink& sink);

 private:
  Scheduler() = default;
  Result<Job> job() const;

  ScheduleRequest request_;
  std::unique_ptr<Pipeline> pipeline_;
  std::optional<std::future<Result<Job>>> pending_;
};

}  // namespace avatara::pipeline
