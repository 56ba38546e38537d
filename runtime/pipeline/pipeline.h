// The paper's pipeline of XML transducers (section 3): each stage takes an XML tree and returns
// a modified tree; each runs in its own thread; trees pass between them through queues, so
// while one script is being synthesised the next is already being parsed. The stage list comes
// from a configuration XML; stages are looked up by name in a registry that plugins may add
// their own filter stages to.
#pragma once

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <pugixml.hpp>

#include "runtime/core/result.h"
#include "runtime/speech/reading_files.h"
#include "runtime/speech/script_converter.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::pipeline {

struct Schedule;
class RecordingReader;

// What travels down the pipeline: the tree, the audio a TTS stage made (trees do not carry
// audio), the typed schedule the compile stage made, and warnings for the user (an unknown tag
// skipped).
struct Job {
  std::shared_ptr<pugi::xml_document> tree = std::make_shared<pugi::xml_document>();
  std::shared_ptr<speech::Speech> audio;
  std::shared_ptr<const Schedule> schedule;  // what the compile stage made of the tree
  std::vector<std::string> warnings;
  std::string source;  // file name or "<text>", for messages
  std::string script;  // the script's text, which the parse stage reads (with line numbers)
  // The script wraps a plain text the user gave (textJob): positions in messages are in that
  // text, not in the wrapper.
  bool plainText = false;
};

class PipelineStage {
 public:
  virtual ~PipelineStage() = default;
  virtual const std::string& name() const = 0;
  // Transforms the job's tree; an error stops this job (others go on).
  virtual Status process(Job& job) = 0;
};

// Everything stages may need from their surroundings.
struct StageContext {
  speech::TtsEngine* tts = nullptr;  // used by the TTS stage from its own thread only
  std::map<std::string, std::filesystem::path> phonemeMaps;  // language → map file
  std::map<std::string, std::filesystem::path> behaviourRules;  // language → rules file
  std::map<std::string, speech::ReadingFiles> readings;  // language → dictionaries its script is read with (zh: hanzi → pinyin)
  // Simplified ↔ traditional Chinese for the Mandarin reader (plugins::OpenccScripts); without
  // it, simplified characters the reading dictionary lacks are not read.
  std::shared_ptr<const speech::ScriptConverter> chineseScripts;
  // The expressions the avatar's face knows: a script naming another is warned about, with the
  // nearest known names. Empty: not checked.
  std::vector<std::string> expressions;
  // The communicative functions gestures may name (the motion database's taxonomy); a script
  // naming another is warned about likewise. Empty: not checked.
  std::vector<std::string> gestureFunctions;
  // Reads recordings a script names in place of the voice (BML's prerecorded speech); null:
  // those are warned about and their text is spoken.
  std::shared_ptr<RecordingReader> recordings;
  double framesPerSecond = 30.0;
  // Event-based scheduling: the TTS stage decides visemes from the engine's events as it speaks
  // (the lipsync stage then has nothing left to do); time-based otherwise.
  bool eventBased = false;
};

using StageFactory = std::function<Result<std::unique_ptr<PipelineStage>>(const StageContext&, const pugi::xml_node& config)>;

class StageRegistry {
 public:
  // The built-in stages: parse, recommend, tts, lipsync, compile.
  static StageRegistry withBuiltins();
  void add(const std::string& name, StageFactory factory);
  const StageFactory* find(const std::string& name) const;

 private:
  std::map<std::string, StageFactory> factories_;
};

class Pipeline {
 public:
  // <pipeline version="1"><stage name="parse"/>...</pipeline>
  static Result<std::unique_ptr<Pipeline>> fromConfig(const std::filesystem::path& config, const StageRegistry& registry,
                                                      const StageContext& context);
  static Result<std::unique_ptr<Pipeline>> fromStages(std::vector<std::unique_ptr<PipelineStage>> stages);
  // The default stage list: parse, recommend, tts, lipsync, compile (samples/pipeline/default.xml).
  static Result<std::unique_ptr<Pipeline>> standard(const StageRegistry& registry, const StageContext& context);
  ~Pipeline();

  std::future<Result<Job>> submit(Job job);
  std::size_t stageCount() const { return stages_.size(); }

 private:
  struct Item {
    Job job;
    std::shared_ptr<std::promise<Result<Job>>> promise;
  };
  struct Queue {
    std::mutex mutex;
    std::condition_variable ready;
    std::deque<Item> items;
    bool closed = false;
  };
  Pipeline() = default;
  Status start();
  void runStage(std::size_t index);

  std::vector<std::unique_ptr<PipelineStage>> stages_;
  std::vector<std::unique_ptr<Queue>> queues_;  // queues_[i] feeds stages_[i]
  std::vector<std::thread> threads_;
};

}  // namespace avatara::pipeline
