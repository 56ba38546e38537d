#include "runtime/pipeline/stages.h"

#include <map>

#include "runtime/core/xml_text.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/speech/event_lip_sync.h"
#include "runtime/pipeline/stage_support.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

class TtsStage final : public NamedStage {
 public:
  TtsStage(speech::TtsEngine* engine, std::map<std::string, speech::PhonemeMap> eventMaps, double fps)
      : NamedStage("tts"), engine_(engine), eventMaps_(std::move(eventMaps)), fps_(fps) {}

  Status process(Job& job) override {
    job.audio = std::make_shared<speech::Speech>();
    for (xml_node u : job.tree->child("performance").children("utterance")) {
      std::map<std::string, int> pauses;
      for (xml_node p : u.children("pause")) pauses[p.attribute("after").value()] += p.attribute("ms").as_int();
      std::string ssml = "<speak>";
      std::vector<xml_node> words;
      for (xml_node w : u.children("word")) {
        words.push_back(w);
        const std::string id = w.attribute("id").value();
        ssml += "<mark name=\"" + id + "\"/>";
        const std::string spoken = xml_text::escape(w.attribute("spoken").value());
        ssml += w.attribute("emphasis") ? "<emphasis>" + spoken + "</emphasis> " : spoken + " ";
        if (auto p = pauses.find(id); p != pauses.end()) ssml += "<break time=\"" + std::to_string(p->second) + "ms\"/>";
      }
      ssml += "</speak>";
      const double offset = job.audio->duration();
      double end = offset;
      if (!words.empty()) {
        // Event-based: visemes are decided from the phoneme events while the engine speaks.
        std::unique_ptr<speech::EventLipSync> live;
        speech::EventSink sink;
        const int rate = engine_->sampleRate();
        if (auto map = eventMaps_.find(u.attribute("lang").value()); map != eventMaps_.end()) {
          speech::LipSyncOptions options;
          options.framesPerSecond = fps_;
          live = std::make_unique<speech::EventLipSync>(
              map->second, options, [&u, offset](const speech::VisemeSegment& s) { appendViseme(u, s, offset); });
          sink = [&](const speech::SpeechEvent& e) { live->onEvent(e, rate); };
        }
        auto spoken = engine_->synthesize({ssml, u.attribute("lang").value(), true}, sink);
        if (!spoken) return spoken.error();
        if (live) live->finish(spoken->duration());
        if (job.audio->sampleRate == 0) job.audio->sampleRate = spoken->sampleRate;
        const std::size_t base = job.audio->samples.size();
        job.audio->samples.insert(job.audio->samples.end(), spoken->samples.begin(), spoken->samples.end());
        std::map<std::string, double> starts;
        std::vector<double> wordEvents;  // espeak-ng drops a mark that follows a sentence's end
        for (const auto& e : spoken->events) {
          const double t = offset + spoken->seconds(e.sample);
          if (e.kind == speech::SpeechEventKind::Mark) starts[e.name] = t;
          if (e.kind == speech::SpeechEventKind::Word) wordEvents.push_back(t);
          if (e.kind == speech::SpeechEventKind::Phoneme) {
            xml_node p = u.append_child("phoneme");
            p.append_attribute("name") = e.name.c_str();
            p.append_attribute("start") = t;
          }
          speech::SpeechEvent shifted = e;
          shifted.sample += base;
          job.audio->events.push_back(shifted);
        }
        end = job.audio->duration();
        for (std::size_t i = 0; i < words.size(); ++i) {
          const std::string id = words[i].attribute("id").value();
          const double previous = i ? words[i - 1].attribute("start").as_double() : offset - 1.0;
          double start = i ? previous : offset;
          if (starts.count(id)) {
            start = starts[id];
          } else {
            // No mark: the first word event after the previous word's start.
            for (double t : wordEvents)
              if (t > previous + 1e-6) {
                start = t;
                break;
              }
          }
          words[i].append_attribute("start") = start;
          words[i].append_attribute("end") = end;  // until the next word starts, below
          if (i > 0) words[i - 1].attribute("end") = std::max(start, words[i - 1].attribute("start").as_double());
        }
      }
      u.append_attribute("start") = offset;
      u.append_attribute("end") = end;
    }
    return success();
  }

 private:
  speech::TtsEngine* engine_;
  std::map<std::string, speech::PhonemeMap> eventMaps_;
  double fps_;
};

}  // namespace

Result<std::unique_ptr<PipelineStage>> makeTtsStage(const StageContext& context, const pugi::xml_node& config) {
  if (!context.tts) return Error{"the tts stage needs a TTS engine"};
  std::map<std::string, speech::PhonemeMap> eventMaps;
  const bool eventBased = context.eventBased || std::string_view(config.attribute("mode").value()) == "event";
  if (eventBased)
    for (const auto& [language, file] : context.phonemeMaps) {
      AVATARA_TRY(map, speech::loadPhonemeMap(file));
      eventMaps[language] = std::move(map);
    }
  return std::unique_ptr<PipelineStage>(new TtsStage(context.tts, std::move(eventMaps), context.framesPerSecond));
}

}  // namespace avatara::pipeline
