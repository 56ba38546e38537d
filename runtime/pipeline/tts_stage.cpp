#include "runtime/pipeline/stages.h"

#include <map>

#include "runtime/core/limits.h"
#include "runtime/core/utf8.h"
#include "runtime/core/xml_text.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/pipeline/recorded_speech.h"
#include "runtime/pipeline/stage_support.h"
#include "runtime/pipeline/word_timing.h"
#include "runtime/speech/event_lip_sync.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

class TtsStage final : public NamedStage {
 public:
  TtsStage(speech::TtsEngine* engine, std::map<std::string, speech::PhonemeMap> eventMaps, double fps,
           std::shared_ptr<RecordingReader> recordings)
      : NamedStage("tts"), engine_(engine), eventMaps_(std::move(eventMaps)), fps_(fps), recordings_(std::move(recordings)) {}

  Status process(Job& job) override {
    job.audio = std::make_shared<speech::Speech>();
    for (xml_node u : job.tree->child("performance").children("utterance")) {
      if (u.attribute("recording") && recordings_) {
        AVATARA_CHECK(playRecording(job, u));
        continue;
      }
      // Pauses after the same word add up, to no more than one pause can be.
      std::map<std::string, long long> pauses;
      for (xml_node p : u.children("pause")) {
        long long& ms = pauses[p.attribute("after").value()];
        ms = std::min<long long>(ms + p.attribute("ms").as_llong(), static_cast<long long>(limits::kMaxPauseSeconds * 1000));
      }
      std::string ssml = "<speak>";
      std::vector<xml_node> words;
      std::vector<WordInText> inText;  // where each word is in the SSML, in characters
      for (xml_node w : u.children("word")) {
        words.push_back(w);
        const std::string id = w.attribute("id").value();
        ssml += "<mark name=\"" + id + "\"/>";
        const std::string spoken = xml_text::escape(w.attribute("spoken").value());
        if (w.attribute("emphasis")) ssml += "<emphasis>";
        inText.push_back({utf8::length(ssml), utf8::length(spoken)});
        ssml += w.attribute("emphasis") ? spoken + "</emphasis> " : spoken + " ";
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
        for (const auto& e : spoken->events) {
          const double t = offset + spoken->seconds(e.sample);
          if (e.kind == speech::SpeechEventKind::Mark) starts[e.name] = t;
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
        if (end > limits::kMaxPerformanceSeconds)
          return Error{"the speech is longer than " + std::to_string(int(limits::kMaxPerformanceSeconds)) +
                       " s; cut the script, or schedule it sentence by sentence (schedule --stream; docs/limits.md)"};
        std::vector<WordSpan> spans = wordSpans(inText, *spoken, offset, end);
        // An engine without word events: the marks say where words start.
        const bool heard = std::any_of(spans.begin(), spans.end(), [](const WordSpan& s) { return s.heard; });
        for (std::size_t i = 0; i < words.size() && !heard; ++i) {
          const auto mark = starts.find(words[i].attribute("id").value());
          spans[i].start = mark != starts.end() ? mark->second : i ? spans[i - 1].start : offset;
          spans[i].end = end;
          if (i) spans[i - 1].end = std::max(spans[i].start, spans[i - 1].start);
        }
        for (std::size_t i = 0; i < words.size(); ++i) {
          words[i].append_attribute("start") = spans[i].start;
          words[i].append_attribute("end") = spans[i].end;
        }
      }
      u.append_attribute("start") = offset;
      u.append_attribute("end") = end;
    }
    return success();
  }

 private:
  // A recording in place of the voice: its sound appended, its words timed and its visemes
  // decided from it (so the lipsync stage leaves it alone).
  Status playRecording(Job& job, xml_node u) {
    std::string transcript;
    std::vector<xml_node> words;
    for (xml_node w : u.children("word")) {
      words.push_back(w);
      transcript += std::string(transcript.empty() ? "" : " ") + w.attribute("text").value();
    }
    const double offset = job.audio->duration();
    const int rate = job.audio->sampleRate ? job.audio->sampleRate : engine_->sampleRate();
    auto recorded = recordings_->read(u.attribute("recording").value(), transcript, u.attribute("lang").value(), rate, fps_);
    if (!recorded) return recorded.error();
    if (job.audio->sampleRate == 0) job.audio->sampleRate = rate;
    job.audio->samples.insert(job.audio->samples.end(), recorded->audio.samples.begin(), recorded->audio.samples.end());
    const double end = job.audio->duration();
    auto heard = recorded->schedule.words;
    // A recording classified frame by frame has no word times: the words share the span where
    // the mouth moves, by their length.
    if (heard.empty() && !words.empty()) {
      double from = -1, to = 0;
      for (const speech::VisemeSegment& v : recorded->schedule.visemes)
        if (v.viseme != speech::kNeutralViseme) {
          if (from < 0) from = v.start;
          to = v.end;
        }
      if (from < 0) from = 0, to = recorded->audio.duration();
      double letters = 0;
      for (xml_node w : words) letters += std::max<std::size_t>(1, std::string_view(w.attribute("spoken").value()).size());
      double t = from;
      for (xml_node w : words) {
        const double length = (to - from) * double(std::max<std::size_t>(1, std::string_view(w.attribute("spoken").value()).size())) / letters;
        heard.push_back({w.attribute("text").value(), t, t + length});
        t += length;
      }
    }
    for (std::size_t i = 0; i < words.size(); ++i) {
      // Words in the text's order; one the aligner did not report takes the end of the one before.
      const double start = i < heard.size() ? offset + heard[i].start : (i ? words[i - 1].attribute("end").as_double() : offset);
      const double stop = i < heard.size() ? offset + heard[i].end : start;
      words[i].append_attribute("start") = start;
      words[i].append_attribute("end") = stop;
    }
    for (const speech::VisemeSegment& v : recorded->schedule.visemes) appendViseme(u, v, offset);
    u.append_attribute("start") = offset;
    u.append_attribute("end") = end;
    return success();
  }

  speech::TtsEngine* engine_;
  std::map<std::string, speech::PhonemeMap> eventMaps_;
  double fps_;
  std::shared_ptr<RecordingReader> recordings_;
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
  return std::unique_ptr<PipelineStage>(new TtsStage(context.tts, std::move(eventMaps), context.framesPerSecond, context.recordings));
}

}  // namespace avatara::pipeline
