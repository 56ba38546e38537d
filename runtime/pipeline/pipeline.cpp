#include "runtime/pipeline/pipeline.h"

#include <new>
#include <system_error>

#include "runtime/core/limits.h"
#include "runtime/core/xml_file.h"

namespace avatara::pipeline {

void StageRegistry::add(const std::string& name, StageFactory factory) { factories_[name] = std::move(factory); }

const StageFactory* StageRegistry::find(const std::string& name) const {
  auto it = factories_.find(name);
  return it == factories_.end() ? nullptr : &it->second;
}

Result<std::unique_ptr<Pipeline>> Pipeline::fromStages(std::vector<std::unique_ptr<PipelineStage>> stages) {
  if (stages.empty()) return Error{"a pipeline needs at least one stage"};
  if (stages.size() > limits::kMaxPipelineStages)
    return Error{"a pipeline of " + std::to_string(stages.size()) + " stages; at most " + std::to_string(limits::kMaxPipelineStages) +
                 " are allowed (each runs a thread; docs/limits.md)"};
  std::unique_ptr<Pipeline> pipeline(new Pipeline());
  pipeline->stages_ = std::move(stages);
  AVATARA_CHECK(pipeline->start());
  return pipeline;
}

Result<std::unique_ptr<Pipeline>> Pipeline::fromConfig(const std::filesystem::path& config, const StageRegistry& registry,
                                                       const StageContext& context) {
  AVATARA_TRY(xml, XmlFile::load(config));
  if (std::string_view(xml.root().name()) != "pipeline") return xml.error(xml.root(), "the root element must be <pipeline>");
  AVATARA_CHECK(xml.allowChildren(xml.root(), {"stage"}));
  std::vector<std::unique_ptr<PipelineStage>> stages;
  for (pugi::xml_node node : xml.root().children("stage")) {
    if (stages.size() == limits::kMaxPipelineStages)
      return xml.error(node, "more than " + std::to_string(limits::kMaxPipelineStages) + " stages (each runs a thread; docs/limits.md)");
    AVATARA_TRY(name, xml.text(node, "name"));
    const StageFactory* factory = registry.find(name);
    if (!factory) return xml.error(node, "no stage named '" + name + "' (built in: parse, recommend, tts, lipsync, compile)");
    auto stage = (*factory)(context, node);
    if (!stage) return xml.error(node, stage.error().message);
    stages.push_back(std::move(stage).value());
  }
  return fromStages(std::move(stages));
}

Result<std::unique_ptr<Pipeline>> Pipeline::standard(const StageRegistry& registry, const StageContext& context) {
  std::vector<std::unique_ptr<PipelineStage>> stages;
  for (const char* name : {"parse", "recommend", "tts", "lipsync", "compile"}) {
    AVATARA_TRY(stage, (*registry.find(name))(context, pugi::xml_node()));
    stages.push_back(std::move(stage));
  }
  return fromStages(std::move(stages));
}

Status Pipeline::start() {
  for (std::size_t i = 0; i <= stages_.size(); ++i) queues_.push_back(std::make_unique<Queue>());
  try {
    for (std::size_t i = 0; i < stages_.size(); ++i) threads_.emplace_back([this, i] { runStage(i); });
  } catch (const std::system_error& e) {
    // The system has no thread left for a stage: the ones started are stopped by the destructor.
    return Error{"cannot start the pipeline's " + std::to_string(stages_.size()) + " threads: " + e.what()};
  }
  return success();
}

Pipeline::~Pipeline() {
  if (queues_.empty()) return;
  {
    std::lock_guard lock(queues_[0]->mutex);
    queues_[0]->closed = true;
  }
  queues_[0]->ready.notify_all();
  for (auto& t : threads_) t.join();
}

std::future<Result<Job>> Pipeline::submit(Job job) {
  auto promise = std::make_shared<std::promise<Result<Job>>>();
  auto future = promise->get_future();
  {
    std::lock_guard lock(queues_[0]->mutex);
    queues_[0]->items.push_back({std::move(job), promise});
  }
  queues_[0]->ready.notify_one();
  return future;
}

void Pipeline::runStage(std::size_t index) {
  Queue& in = *queues_[index];
  Queue& out = *queues_[index + 1];
  const bool last = index + 1 == stages_.size();
  while (true) {
    std::unique_lock lock(in.mutex);
    in.ready.wait(lock, [&] { return in.closed || !in.items.empty(); });
    if (in.items.empty()) {
      // Closed and drained: close the next queue so the stage after this one ends too.
      lock.unlock();
      {
        std::lock_guard next(out.mutex);
        out.closed = true;
      }
      out.ready.notify_all();
      return;
    }
    Item item = std::move(in.items.front());
    in.items.pop_front();
    lock.unlock();
    // A stage that throws (out of memory on a huge job) fails that job, not the process.
    Status status = success();
    try {
      status = stages_[index]->process(item.job);
    } catch (const std::bad_alloc&) {
      status = Error{"out of memory"};
    } catch (const std::exception& e) {
      status = Error{e.what()};
    }
    if (!status) {
      item.promise->set_value(Error{item.job.source + ": stage " + stages_[index]->name() + ": " + status.error().message});
      continue;
    }
    if (last) {
      item.promise->set_value(std::move(item.job));
      continue;
    }
    {
      std::lock_guard next(out.mutex);
      out.items.push_back(std::move(item));
    }
    out.ready.notify_one();
  }
}

}  // namespace avatara::pipeline
