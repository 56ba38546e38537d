#include "runtime/pipeline/stages.h"

#include "runtime/core/xml_text.h"
#include "runtime/pipeline/stage_support.h"

namespace avatara::pipeline {

Job scriptJob(std::string scriptText, std::string source) {
  Job job;
  job.script = std::move(scriptText);
  job.source = std::move(source);
  return job;
}

Job textJob(const std::string& text, const std::string& language) {
  Job job = scriptJob("<script version=\"1\" lang=\"" + language + "\"><sentence>" + xml_text::escape(text) + "</sentence></script>", "<text>");
  job.plainText = true;
  return job;
}

StageRegistry StageRegistry::withBuiltins() {
  StageRegistry registry;
  registry.add("parse", makeParseStage);
  registry.add("recommend", makeRecommendStage);
  registry.add("tts", makeTtsStage);
  registry.add("lipsync", makeLipSyncStage);
  registry.add("compile", makeCompileStage);
  return registry;
}

}  // namespace avatara::pipeline
