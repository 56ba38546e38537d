// Scripts and BML through the stages that read them (parse, then the behaviour rules), with
// the sample avatar's speech knowledge: the first byte picks the language of a plain text, or
// the bytes are a script. Then the compile stage, which solves BML's timing, with every word
// given a third of a second in turn where the voice would have timed it (the fuzzer runs no
// TTS; the solver and the composition of blocks are what it exercises).
#include "fuzz/fuzz_support.h"
#include "runtime/core/data_path.h"
#include "runtime/pipeline/pipeline.h"
#include "runtime/pipeline/stages.h"

using namespace avatara;

namespace {

struct Stages {
  std::unique_ptr<pipeline::PipelineStage> parse, recommend, compile;
};

// Built once: the Mandarin reader loads its dictionaries on the first Chinese text.
Stages& stages() {
  static Stages s = [] {
    pipeline::StageContext context;
    for (const char* language : {"en", "zh"}) {
      context.phonemeMaps[language] = fuzz::sourcePath(std::string("samples/speech/phonemes_") + language + ".xml");
      context.behaviourRules[language] = fuzz::sourcePath(std::string("samples/speech/behaviour_rules_") + language + ".xml");
    }
    const DataSearchPath data = DataSearchPath::fromEnvironment();
    auto readings = data.resolve("terra_pinyin.dict.yaml", fuzz::scratch());
    auto words = data.resolve("pinyin_simp.dict.yaml", fuzz::scratch());
    if (readings && words) context.readings["zh"] = {*readings, *words};
    context.expressions = {"joy", "smile", "anger", "sadness", "surprise"};
    context.gestureFunctions = {"greeting", "offer", "point-addressee", "negation"};
    Stages built;
    built.parse = std::move(pipeline::makeParseStage(context, {})).value();
    built.recommend = std::move(pipeline::makeRecommendStage(context, {})).value();
    built.compile = std::move(pipeline::makeCompileStage(context, {})).value();
    return built;
  }();
  return s;
}

}  // namespace

extern "C" int AVATARA_FUZZ_ENTRY(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string_view text = fuzz::bytesOf(data + 1, size - 1);
  pipeline::Job job = data[0] == 'e'   ? pipeline::textJob(std::string(text), "en")
                      : data[0] == 'z' ? pipeline::textJob(std::string(text), "zh")
                                       : pipeline::scriptJob(std::string(fuzz::bytesOf(data, size)), "fuzz.xml");
  const Status parsed = stages().parse->process(job);
  fuzz::note(parsed);
  if (!parsed) return 0;
  fuzz::note(stages().recommend->process(job));
  double t = 0.0;
  for (pugi::xml_node u : job.tree->child("performance").children("utterance")) {
    u.append_attribute("start") = t;
    for (pugi::xml_node w : u.children("word")) {
      w.append_attribute("start") = t;
      w.append_attribute("end") = t += 0.3;
    }
    u.append_attribute("end") = t;
  }
  fuzz::note(stages().compile->process(job));
  return 0;
}
