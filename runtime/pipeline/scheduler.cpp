#include "runtime/pipeline/scheduler.h"

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/face/face_knowledge.h"
#include "runtime/model/avatar.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/stages.h"

namespace avatara::pipeline {

StageContext stageContextFor(const model::Avatar& avatar, speech::TtsEngine* tts, double framesPerSecond, bool eventBased) {
  StageContext context;
  context.tts = tts;
  context.phonemeMaps = avatar.phonemeMaps();
  context.behaviourRules = avatar.behaviourRules();
  context.readings = avatar.readings();
  for (const model::Part& part : avatar.parts) {
    if (part.motion.face.empty()) continue;
    const model::FaceFiles& f = part.motion.face;
    if (auto knowledge = face::loadFaceKnowledge(f.actionUnits, f.expressions, f.visemes))
      for (const face::Expression& e : knowledge->expressions) context.expressions.push_back(e.name);
  }
  context.framesPerSecond = framesPerSecond;
  context.eventBased = eventBased;
  return context;
}

Scheduler::~Scheduler() = default;

Result<std::unique_ptr<Scheduler>> Scheduler::create(const model::Avatar& avatar, speech::TtsEngine& tts,
                                                     const ScheduleRequest& request, const StageRegistry& registry) {
  if (bool(request.text) == bool(request.script)) return Error{"give exactly one of a text or a script"};
  std::unique_ptr<Scheduler> s(new Scheduler());
  s->request_ = request;
  StageContext context = stageContextFor(avatar, &tts, request.framesPerSecond, request.eventBased);
  context.chineseScripts = request.chineseScripts;
  context.gestureFunctions = request.gestureFunctions;
  context.recordings = request.recordings;
  if (request.config) {
    AVATARA_TRY(p, Pipeline::fromConfig(*request.config, registry, context));
    s->pipeline_ = std::move(p);
  } else {
    AVATARA_TRY(p, Pipeline::standard(registry, context));
    s->pipeline_ = std::move(p);
  }
  return s;
}

Result<Job> Scheduler::job() const {
  if (!request_.script) return textJob(*request_.text, request_.language);
  AVATARA_TRY(text, readFileBounded(*request_.script, limits::kMaxScriptBytes, "a script"));
  return scriptJob(std::move(text), request_.script->string());
}

Status Scheduler::submit() {
  AVATARA_TRY(j, job());
  pending_ = pipeline_->submit(std::move(j));
  return success();
}

namespace {

Status strictly(const std::string& source, const std::vector<std::string>& warnings) {
  if (warnings.empty()) return success();
  std::string message = source + ": " + std::to_string(warnings.size()) + " thing" + (warnings.size() == 1 ? " is" : "s are") +
                        " not realised, and --strict allows none:";
  for (const std::string& w : warnings) message += "\n  " + w;
  return Error{message};
}

}  // namespace

Result<Job> Scheduler::wait() {
  if (!pending_) AVATARA_CHECK(submit());
  auto done = pending_->get();
  pending_.reset();
  if (!done) return done.error();
  if (!done->schedule) return Error{done->source + ": the pipeline has no compile stage, so it makes no schedule"};
  if (request_.strict) AVATARA_CHECK(strictly(done->source, done->warnings));
  return std::move(done).value();
}

Result<StreamSummary> Scheduler::stream(const SentenceSink& sink) {
  AVATARA_TRY(j, job());
  AVATARA_TRY(summary, streamScript(*pipeline_, j.script, j.source, sink));
  if (request_.strict) AVATARA_CHECK(strictly(j.source, summary.warnings));
  return summary;
}

}  // namespace avatara::pipeline
