#include "runtime/pipeline/pipeline.h"

#include "runtime/core/xml_file.h"

namespace avatara::pipeline {

void StageRegistry::add(const std::string& name, StageFactory factory) { factories_[name] = std::move(factory); }

const StageFactory* StageRegistry::find(const std::string& name) const {
  auto it = factories_.find(name);
  return it == factories_.end() ? nullptr : &it->second;
}

Result<std::unique_ptr<Pipeline>> Pipeline::fromStages(std::vector<std::unique_ptr<PipelineStage>> stages) {
  if (stages.empty()) return Error{"a pipeline needs at least one stage"};
  std::unique_ptr<Pipeline> pipeline(new Pipeline());
  pipeline->stages_ = std::move(stages);
  pipeline->start();
  return pipeline;
}

Result<std::unique_ptr<Pipeline>> Pipeline::fromConfig(const std::filesystem::path& config, const StageRegistry& registry,
                                                       const StageContext& context) {
  AVATARA_TRY(xml, XmlFile::load(config));
  if (std::string_view(xml.root().name()) != "pipeline") return xml.error(xml.root(), "the root element must be <pipeline>");
  AVATARA_CHECK(xml.allowChildren(xml.root(), {"stage"}));
  std::vector<std::unique_ptr<PipelineStage>> stages;
  for (pugi::xml_node node : xml.root().children("stage")) {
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

void Pipeline::start() {
  for (std::size_t i = 0; i <= stages_.size(); ++i) queues_.push_back(std::make_unique<Queue>());
  for (std::size_t i = 0; i < stages_.size(); ++i) threads_.emplace_back([this, i] { runStage(i); });
}

Pipeline::~Pipeline() {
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
    Status status = stages_[index]->process(item.job);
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
