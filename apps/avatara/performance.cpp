#include "apps/avatara/performance.h"

#include <charconv>
#include <fstream>
#include <iostream>

#include "plugins/espeak/espeak_engine.h"
#include "runtime/pipeline/stages.h"
#include "runtime/pipeline/streaming.h"

namespace avatara::cli {

const std::vector<FlagSpec> kPerformanceFlags = {
    {"avatar", "FILE", "avatar description (its <phonemes> maps and <behaviour-rules>)"},
    {"text", "TEXT", "plain text to say (Mandarin in tone-numbered pinyin: \"ni3 hao3\")"},
    {"lang", "en|zh", "language of --text (default en)"},
    {"script", "FILE.xml", "an XML-tagged script or BML 1.0 (docs/script.md)"},
    {"config", "FILE.xml", "a pipeline configuration (default: parse, recommend, tts, lipsync, compile)"},
    {"fps", "N", "frames per second (default 30)"},
    {"mode", "time|event", "scheduling: from the finished timings, or from the TTS's events as it speaks"},
};

Result<PerformanceRequest> performanceRequest(const Flags& flags) {
  PerformanceRequest r;
  r.text = flags.get("text");
  r.script = flags.get("script");
  r.config = flags.get("config");
  if (bool(r.text) == bool(r.script)) return Error{"give exactly one of --text or --script"};
  r.language = flags.get("lang").value_or("en");
  const std::string mode = flags.get("mode").value_or("time");
  if (mode != "time" && mode != "event") return Error{"--mode must be time or event"};
  r.eventBased = mode == "event";
  if (r.language != "en" && r.language != "zh") return Error{"--lang must be en or zh"};
  if (auto v = flags.get("fps")) {
    auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), r.framesPerSecond);
    if (ec != std::errc() || end != v->data() + v->size() || r.framesPerSecond < 5.0 || r.framesPerSecond > 120.0)
      return Error{"--fps must be 5..120"};
  }
  return r;
}

PerformanceBuilder::~PerformanceBuilder() = default;

Result<std::unique_ptr<PerformanceBuilder>> PerformanceBuilder::create(const model::Avatar& avatar, const PerformanceRequest& request) {
  std::unique_ptr<PerformanceBuilder> b(new PerformanceBuilder());
  b->request_ = request;
  AVATARA_TRY(engine, plugins::EspeakEngine::create());
  b->engine_ = std::move(engine);
  pipeline::StageContext context;
  context.tts = b->engine_.get();
  context.phonemeMaps = avatar.phonemeMaps();
  context.behaviourRules = avatar.behaviourRules();
  context.readings = avatar.readings();
  context.framesPerSecond = request.framesPerSecond;
  context.eventBased = request.eventBased;
  const auto registry = pipeline::StageRegistry::withBuiltins();
  if (request.config) {
    AVATARA_TRY(p, pipeline::Pipeline::fromConfig(*request.config, registry, context));
    b->pipeline_ = std::move(p);
  } else {
    AVATARA_TRY(p, pipeline::Pipeline::standard(registry, context));
    b->pipeline_ = std::move(p);
  }
  return b;
}

Status PerformanceBuilder::submit() {
  pipeline::Job job;
  if (request_.script) {
    std::ifstream in(*request_.script, std::ios::binary);
    if (!in) return errorAt(*request_.script, "cannot open");
    job = pipeline::scriptJob(std::string(std::istreambuf_iterator<char>(in), {}), *request_.script);
  } else {
    job = pipeline::textJob(*request_.text, request_.language);
  }
  pending_ = pipeline_->submit(std::move(job));
  return success();
}

Status PerformanceBuilder::stream(pugi::xml_document& into) {
  std::string text, source = "<text>";
  if (request_.script) {
    std::ifstream in(*request_.script, std::ios::binary);
    if (!in) return errorAt(*request_.script, "cannot open");
    text.assign(std::istreambuf_iterator<char>(in), {});
    source = *request_.script;
  } else {
    text = pipeline::textJob(*request_.text, request_.language).script;
  }
  pugi::xml_node protocol = into.append_child("control-protocol");
  protocol.append_attribute("version") = pipeline::kControlProtocolVersion;
  protocol.append_attribute("audio-offset") = 0.0;
  std::size_t done = 0;
  auto summary = pipeline::streamScript(*pipeline_, text, source, [&](const pipeline::Job&, const pugi::xml_node& sentence, double at) {
    pipeline::appendShifted(protocol, sentence, at);
    if (++done % 100 == 0) std::cerr << "sentences scheduled: " << done << "\n";
    return success();
  });
  if (!summary) return summary.error();
  for (const auto& w : summary->warnings) std::cerr << "avatara schedule: warning: " << w << "\n";
  protocol.append_attribute("duration") = summary->duration;
  return success();
}

Result<pipeline::Job> PerformanceBuilder::wait(const std::string& command) {
  auto done = pending_->get();
  if (!done) return done.error();
  for (const auto& w : done->warnings) std::cerr << "avatara " << command << ": warning: " << w << "\n";
  return std::move(done).value();
}

}  // namespace avatara::cli
