#include "runtime/pipeline/stages.h"

#include <algorithm>
#include <map>

#include "runtime/pipeline/bml_realiser.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/stage_support.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

// The timed performance tree → the typed schedule: every behaviour put on the times of the
// words it is tied to, in the shapes schedule.h decides. The tree stays as it was, for stages
// and tools that read it after.
class CompileStage final : public NamedStage {
 public:
  CompileStage() : NamedStage("compile") {}

  Status process(Job& job) override {
    auto schedule = std::make_shared<Schedule>();
    const xml_node performance = job.tree->child("performance");
    schedule->blinks = std::string_view(performance.attribute("blinks").value()) != "off";
    schedule->life = std::string_view(performance.attribute("life").value()) != "off";
    // BML: the constraints solved now that words have times, the speech moved where they put it.
    if (std::string_view(performance.attribute("timing").value()) == "bml") AVATARA_CHECK(realiseBml(job, *schedule));
    // Word times first, from every utterance: a sentence that changes language is several
    // utterances, and a behaviour in one may end on a word of the next.
    std::map<std::string, std::pair<double, double>, std::less<>> times;
    for (xml_node u : job.tree->child("performance").children("utterance"))
      for (xml_node w : u.children("word")) times[w.attribute("id").value()] = {w.attribute("start").as_double(), w.attribute("end").as_double()};
    for (xml_node u : job.tree->child("performance").children("utterance")) {
      const double utteranceEnd = u.attribute("end").as_double();
      schedule->duration = std::max(schedule->duration, utteranceEnd);
      for (xml_node w : u.children("word")) {
        const double start = w.attribute("start").as_double(), end = w.attribute("end").as_double();
        schedule->words.push_back({w.attribute("text").value(), start, end});
      }
      for (xml_node v : u.children("viseme"))
        schedule->visemes.push_back({v.attribute("id").as_int(speech::kNeutralViseme), v.attribute("start").as_double(),
                                     v.attribute("end").as_double(), v.attribute("phonemes").value()});
      for (xml_node b : u.children("behaviour")) {
        const std::string_view type = b.attribute("type").value();
        auto at = [&](const char* attribute) {
          auto it = times.find(std::string_view(b.attribute(attribute).value()));
          return it == times.end() ? std::pair<double, double>{0.0, 0.0} : it->second;
        };
        if (type == "expression")
          schedule->expressions.push_back(
              expressionOver(b.attribute("name").value(), b.attribute("intensity").as_float(1.0f), at("start").first, at("end").second));
        else if (type == "gesture")
          schedule->gestures.push_back(
              gestureStrokingAt(b.attribute("function").value(), at("stroke").first, b.attribute("intensity").as_float(1.0f)));
        else if (type == "head")
          schedule->head.push_back(headMovementAt(b.attribute("action").value(), at("start").first));
        else if (type == "gaze")
          schedule->gaze.push_back({b.attribute("target").value(), at("start").first, at("start").first, utteranceEnd, 1.0f});
      }
    }
    job.schedule = std::move(schedule);
    return success();
  }
};

}  // namespace

Result<std::unique_ptr<PipelineStage>> makeCompileStage(const StageContext&, const pugi::xml_node&) {
  return std::unique_ptr<PipelineStage>(new CompileStage());
}

}  // namespace avatara::pipeline
