#include "runtime/pipeline/stages.h"

#include <map>

#include "runtime/pipeline/control_protocol.h"
#include "runtime/speech/viseme_track.h"
#include "runtime/pipeline/stage_support.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

class LipSyncStage final : public NamedStage {
 public:
  LipSyncStage(std::map<std::string, speech::PhonemeMap> maps, double fps) : NamedStage("lipsync"), maps_(std::move(maps)), fps_(fps) {}

  Status process(Job& job) override {
    for (xml_node u : job.tree->child("performance").children("utterance")) {
      const std::string language = u.attribute("lang").value();
      if (u.child("viseme")) continue;  // decided already, event-based, by the TTS stage
      auto map = maps_.find(language);
      if (map == maps_.end()) return Error{"no phoneme map for language '" + language + "'"};
      std::vector<speech::PhonemeTiming> phonemes;
      for (xml_node p : u.children("phoneme")) phonemes.push_back({p.attribute("name").value(), p.attribute("start").as_double()});
      if (phonemes.empty()) continue;
      speech::LipSyncOptions options;
      options.framesPerSecond = fps_;
      const auto track = speech::lipSync(phonemes, u.attribute("end").as_double(), map->second, options);
      for (const auto& name : track.unmapped) job.warnings.push_back(job.source + ": phoneme '" + name + "' has no viseme; shown as neutral");
      for (const auto& s : track.segments) appendViseme(u, s);
    }
    return success();
  }

 private:
  std::map<std::string, speech::PhonemeMap> maps_;
  double fps_;
};

}  // namespace

Result<std::unique_ptr<PipelineStage>> makeLipSyncStage(const StageContext& context, const pugi::xml_node&) {
  std::map<std::string, speech::PhonemeMap> maps;
  for (const auto& [language, file] : context.phonemeMaps) {
    AVATARA_TRY(map, speech::loadPhonemeMap(file));
    maps[language] = std::move(map);
  }
  return std::unique_ptr<PipelineStage>(new LipSyncStage(std::move(maps), context.framesPerSecond));
}

}  // namespace avatara::pipeline
