#include "runtime/pipeline/stages.h"

#include "runtime/speech/pinyin_dictionary.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

#include "runtime/core/xml_file.h"
#include "runtime/speech/event_lip_sync.h"
#include "runtime/speech/viseme_track.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// A word's text without the punctuation around it (kept for speaking, not for matching).
std::string bare(const std::string& token) {
  std::size_t a = 0, b = token.size();
  while (a < b && std::ispunct(static_cast<unsigned char>(token[a])) && token[a] != '\'') ++a;
  while (b > a && std::ispunct(static_cast<unsigned char>(token[b - 1])) && token[b - 1] != '\'') --b;
  return token.substr(a, b - a);
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

class NamedStage : public PipelineStage {
 public:
  explicit NamedStage(std::string name) : name_(std::move(name)) {}
  const std::string& name() const override { return name_; }

 private:
  std::string name_;
};

// ---- parse -------------------------------------------------------------------------------

class ParseStage final : public NamedStage {
 public:
  explicit ParseStage(std::map<std::string, std::filesystem::path> readings)
      : NamedStage("parse"), readings_(std::move(readings)) {}

  Status process(Job& job) override {
    AVATARA_TRY(xml, XmlFile::parse(job.script, job.source));
    xml_ = &xml;
    job_ = &job;
    out_ = std::make_shared<pugi::xml_document>();
    performance_ = out_->append_child("performance");
    performance_.append_attribute("version") = 1;
    performance_.append_attribute("source") = job.source.c_str();
    words_ = 0;
    const xml_node root = xml.root();
    const std::string kind = root.name();
    if (kind == "script") AVATARA_CHECK(readScript(root));
    else if (kind == "bml") AVATARA_CHECK(readBml(root));
    else return xml.error(root, "the root element must be <script> or <bml>");
    job.tree = out_;
    xml_ = nullptr;
    return success();
  }

 private:
  struct Pending {
    xml_node behaviour;
    const char* attribute;
  };
  std::map<std::string, std::filesystem::path> readings_;  // language → reading dictionary
  std::shared_ptr<speech::PinyinDictionary> pinyin_;       // loaded when first needed

  void warn(const xml_node& node, const std::string& what) {
    job_->warnings.push_back(job_->source + ":" + std::to_string(xml_->lineOf(node)) + ":" +
                             std::to_string(xml_->columnOf(node)) + ": " + what);
  }

  xml_node addWord(const std::string& token, bool emphasis) {
    xml_node word = utterance_.append_child("word");
    const std::string id = "w" + std::to_string(words_++);
    word.append_attribute("id") = id.c_str();
    word.append_attribute("text") = bare(token).c_str();
    word.append_attribute("spoken") = token.c_str();
    if (emphasis) word.append_attribute("emphasis") = 1;
    if (!token.empty() && token.back() == '?') word.append_attribute("question") = 1;
    for (Pending& p : pending_) p.behaviour.append_attribute(p.attribute) = id.c_str();
    pending_.clear();
    lastWord_ = id;
    return word;
  }

  // Text of a Mandarin utterance written in Chinese characters is read as pinyin first: that
  // is what the Mandarin voice pronounces, and what words and visemes are made from.
  std::string readable(const xml_node& node, const std::string& text) {
    if (std::string_view(utterance_.attribute("lang").value()) != "zh" || !speech::PinyinDictionary::hasHan(text)) return text;
    if (!pinyin_) {
      auto file = readings_.find("zh");
      if (file == readings_.end()) {
        warn(node, "Chinese characters need a <reading language=\"zh\"> dictionary in the avatar description; skipped");
        return {};
      }
      auto loaded = speech::PinyinDictionary::load(file->second);
      if (!loaded) {
        warn(node, loaded.error().message);
        return {};
      }
      pinyin_ = std::make_shared<speech::PinyinDictionary>(std::move(*loaded));
    }
    std::size_t unknown = 0;
    std::string out = pinyin_->toPinyin(text, &unknown);
    if (unknown) warn(node, std::to_string(unknown) + " Chinese character(s) have no reading in the dictionary; skipped");
    return out;
  }

  void addText(const xml_node& node, const std::string& raw, bool emphasis) {
    const std::string text = readable(node, raw);
    std::istringstream tokens(text);
    std::string token;
    while (tokens >> token)
      if (!bare(token).empty()) addWord(token, emphasis);
  }

  xml_node behaviour(const char* type) {
    xml_node b = utterance_.append_child("behaviour");
    b.append_attribute("type") = type;
    return b;
  }

  // Mixed content of a <sentence>: words, and tags around or between them.
  void walk(const xml_node& node, bool emphasis) {
    for (xml_node child : node.children()) {
      if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
        addText(child, child.value(), emphasis);
        continue;
      }
      if (child.type() != pugi::node_element) continue;
      const std::string name = child.name();
      if (name == "emphasis") {
        walk(child, true);
      } else if (name == "pause" || name == "break") {
        xml_node pause = utterance_.append_child("pause");
        pause.append_attribute("after") = lastWord_.c_str();
        pause.append_attribute("ms") = child.attribute("ms").as_int(child.attribute("time").as_int(300));
      } else if (name == "expression") {
        xml_node b = behaviour("expression");
        b.append_attribute("name") = child.attribute("name").value();
        b.append_attribute("intensity") = child.attribute("intensity").as_double(1.0);
        pending_.push_back({b, "start"});
        walk(child, emphasis);
        if (b.attribute("start")) b.append_attribute("end") = lastWord_.c_str();
        else utterance_.remove_child(b);
        pending_.erase(std::remove_if(pending_.begin(), pending_.end(), [&](auto& p) { return p.behaviour == b; }), pending_.end());
      } else if (name == "gesture") {
        xml_node b = behaviour("gesture");
        b.append_attribute("function") = child.attribute("function").value();
        if (child.attribute("intensity")) b.append_attribute("intensity") = std::clamp(child.attribute("intensity").as_double(1.0), 0.0, 1.0);
        pending_.push_back({b, "stroke"});
        walk(child, emphasis);
      } else if (name == "head") {
        xml_node b = behaviour("head");
        b.append_attribute("action") = child.attribute("action").value();
        pending_.push_back({b, "start"});
        walk(child, emphasis);
      } else if (name == "gaze") {
        xml_node b = behaviour("gaze");
        b.append_attribute("target") = child.attribute("target").value();
        pending_.push_back({b, "start"});
        walk(child, emphasis);
      } else {
        warn(child, "unknown element <" + name + "> skipped (its text is spoken)");
        walk(child, emphasis);
      }
    }
  }

  // Behaviours still waiting for a word take the last one; with no words at all they go.
  void closeUtterance() {
    for (Pending& p : pending_) {
      if (!lastWord_.empty()) p.behaviour.append_attribute(p.attribute) = lastWord_.c_str();
      else utterance_.remove_child(p.behaviour);
    }
    pending_.clear();
  }

  xml_node newUtterance(const std::string& language) {
    utterance_ = performance_.append_child("utterance");
    utterance_.append_attribute("id") = ("u" + std::to_string(utterances_++)).c_str();
    utterance_.append_attribute("lang") = language.c_str();
    lastWord_.clear();
    return utterance_;
  }

  Status readScript(const xml_node& root) {
    AVATARA_CHECK(xml_->allowAttributes(root, {"version", "lang"}));
    const std::string language = xml_->text(root, "lang", "en");
    for (xml_node child : root.children()) {
      if (child.type() != pugi::node_element) continue;
      if (std::string_view(child.name()) != "sentence") {
        warn(child, std::string("unknown element <") + child.name() + "> skipped (expected <sentence>)");
        continue;
      }
      const std::string lang = xml_->text(child, "lang", language);
      if (lang != "en" && lang != "zh") return xml_->error(child, "attribute 'lang' must be en or zh, got '" + lang + "'");
      newUtterance(lang);
      walk(child, false);
      closeUtterance();
    }
    return success();
  }

  Status readBml(const xml_node& root) {
    const std::string language = xml_->text(root, "lang", xml_->text(root, "xml:lang", "en"));
    newUtterance(language == "zh" ? "zh" : "en");
    std::map<std::string, std::string> syncs;  // "speech:sync" → word id
    // Speech first: the other behaviours refer to its sync points.
    for (xml_node speech : root.children("speech")) {
      const std::string id = speech.attribute("id").value();
      const xml_node text = speech.child("text") ? speech.child("text") : speech;
      std::string first;
      for (xml_node part : text.children()) {
        if (part.type() == pugi::node_pcdata) {
          const std::size_t before = words_;
          addText(part, part.value(), false);
          if (first.empty() && words_ > before) first = "w" + std::to_string(before);
        } else if (std::string_view(part.name()) == "sync" || std::string_view(part.name()) == "mark") {
          syncs[id + ":" + part.attribute("id").value()] = "w" + std::to_string(words_);
        }
      }
      syncs[id + ":start"] = first;
      syncs[id + ":end"] = lastWord_;
    }
    auto resolve = [&](const xml_node& node, const char* attribute) -> std::string {
      const std::string ref = node.attribute(attribute).value();
      if (ref.empty()) return lastWord_.empty() ? "" : "w0";
      auto it = syncs.find(ref);
      if (it != syncs.end() && !it->second.empty() && it->second != "w" + std::to_string(words_)) return it->second;
      if (it != syncs.end()) return lastWord_;  // a sync after the last word
      warn(node, "cannot resolve " + std::string(attribute) + "=\"" + ref + "\" (only speech sync points are supported)");
      return "";
    };
    for (xml_node node : root.children()) {
      if (node.type() != pugi::node_element) continue;
      const std::string name = node.name();
      if (name == "speech") continue;
      if (name == "faceLexeme" || name == "face") {
        xml_node b = behaviour("expression");
        b.append_attribute("name") = lower(node.attribute("lexeme").value()).c_str();
        b.append_attribute("intensity") = node.attribute("amount").as_double(1.0);
        b.append_attribute("start") = resolve(node, "start").c_str();
        b.append_attribute("end") = (node.attribute("end") ? resolve(node, "end") : lastWord_).c_str();
      } else if (name == "head") {
        xml_node b = behaviour("head");
        const std::string lexeme = lower(node.attribute("lexeme").value());
        b.append_attribute("action") = lexeme == "shake" ? "shake" : "nod";
        b.append_attribute("start") = resolve(node, "start").c_str();
      } else if (name == "gaze") {
        xml_node b = behaviour("gaze");
        b.append_attribute("target") = node.attribute("target").value();
        b.append_attribute("start") = resolve(node, "start").c_str();
      } else if (name == "gesture") {
        xml_node b = behaviour("gesture");
        b.append_attribute("function") = lower(node.attribute("lexeme") ? node.attribute("lexeme").value() : node.attribute("type").value()).c_str();
        b.append_attribute("stroke") = resolve(node, node.attribute("stroke") ? "stroke" : "start").c_str();
      } else {
        warn(node, "BML behaviour <" + name + "> is not supported; skipped");
      }
    }
    // Behaviours whose sync points did not resolve are dropped.
    for (xml_node b = utterance_.child("behaviour"); b;) {
      xml_node next = b.next_sibling("behaviour");
      for (const char* a : {"start", "end", "stroke"})
        if (b.attribute(a) && !*b.attribute(a).value()) {
          utterance_.remove_child(b);
          break;
        }
      b = next;
    }
    return success();
  }

  const XmlFile* xml_ = nullptr;
  Job* job_ = nullptr;
  std::shared_ptr<pugi::xml_document> out_;
  xml_node performance_, utterance_;
  std::size_t words_ = 0, utterances_ = 0;
  std::string lastWord_;
  std::vector<Pending> pending_;
};

// ---- recommend -----------------------------------------------------------------------------

struct Rule {
  std::vector<std::string> words;
  bool emphasis = false, question = false;
  std::string type, name, function, action;
  float intensity = 0.5f;
};

class RecommendStage final : public NamedStage {
 public:
  explicit RecommendStage(std::map<std::string, std::vector<Rule>> rules) : NamedStage("recommend"), rules_(std::move(rules)) {}

  Status process(Job& job) override {
    for (xml_node u : job.tree->child("performance").children("utterance")) {
      auto it = rules_.find(u.attribute("lang").value());
      if (it == rules_.end()) continue;
      // Words that already carry a behaviour of a type are left to the script's author.
      std::map<std::string, std::vector<std::string>> taken;
      for (xml_node b : u.children("behaviour"))
        for (const char* a : {"start", "stroke"})
          if (b.attribute(a)) taken[b.attribute(a).value()].push_back(b.attribute("type").value());
      std::vector<xml_node> words;
      std::map<std::string, std::size_t> indexOf;
      for (xml_node w : u.children("word")) {
        indexOf[w.attribute("id").value()] = words.size();
        words.push_back(w);
      }
      // One gesture of a function is enough within a few words ("good morning" greets once).
      std::map<std::string, std::size_t> lastGesture;
      for (xml_node b : u.children("behaviour"))
        if (std::string_view(b.attribute("type").value()) == "gesture" && indexOf.count(b.attribute("stroke").value()))
          lastGesture[b.attribute("function").value()] = indexOf[b.attribute("stroke").value()];
      auto recentlyGestured = [&](const std::string& function, std::size_t i) {
        auto last = lastGesture.find(function);
        return last != lastGesture.end() && (i >= last->second ? i - last->second : last->second - i) <= 3;
      };
      for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string id = words[i].attribute("id").value();
        const std::string text = lower(words[i].attribute("text").value());
        for (const Rule& r : it->second) {
          const bool matches = (!r.words.empty() && std::find(r.words.begin(), r.words.end(), text) != r.words.end()) ||
                               (r.emphasis && words[i].attribute("emphasis")) || (r.question && words[i].attribute("question"));
          if (!matches) continue;
          auto& types = taken[id];
          if (std::find(types.begin(), types.end(), r.type) != types.end()) continue;
          if (r.type == "gesture" && recentlyGestured(r.function, i)) continue;
          types.push_back(r.type);
          if (r.type == "gesture") lastGesture[r.function] = i;
          xml_node b = u.append_child("behaviour");
          b.append_attribute("type") = r.type.c_str();
          b.append_attribute("recommended") = 1;
          if (r.type == "gesture") {
            b.append_attribute("function") = r.function.c_str();
            b.append_attribute("stroke") = id.c_str();
          } else if (r.type == "head") {
            b.append_attribute("action") = r.action.c_str();
            b.append_attribute("start") = id.c_str();
          } else if (r.type == "expression") {
            b.append_attribute("name") = r.name.c_str();
            b.append_attribute("intensity") = r.intensity;
            b.append_attribute("start") = id.c_str();
            b.append_attribute("end") = id.c_str();
          }
        }
      }
    }
    return success();
  }

 private:
  std::map<std::string, std::vector<Rule>> rules_;
};

Result<std::vector<Rule>> loadRules(const std::filesystem::path& file) {
  AVATARA_TRY(xml, XmlFile::load(file));
  if (std::string_view(xml.root().name()) != "behaviour-rules") return xml.error(xml.root(), "the root element must be <behaviour-rules>");
  AVATARA_CHECK(xml.allowChildren(xml.root(), {"rule"}));
  std::vector<Rule> rules;
  for (xml_node node : xml.root().children("rule")) {
    AVATARA_CHECK(xml.allowAttributes(node, {"words", "emphasis", "question", "behaviour", "name", "function", "action", "intensity"}));
    Rule r;
    std::istringstream words(node.attribute("words").value());
    for (std::string w; words >> w;) r.words.push_back(lower(w));
    r.emphasis = std::string_view(node.attribute("emphasis").value()) == "true";
    r.question = std::string_view(node.attribute("question").value()) == "true";
    AVATARA_TRY(type, xml.text(node, "behaviour"));
    if (type != "gesture" && type != "head" && type != "expression")
      return xml.error(node, "attribute 'behaviour' must be gesture, head or expression");
    r.type = type;
    r.name = xml.text(node, "name", "");
    r.function = xml.text(node, "function", "");
    r.action = xml.text(node, "action", "nod");
    AVATARA_TRY(intensity, xml.number(node, "intensity", 0.5f));
    r.intensity = intensity;
    if (r.words.empty() && !r.emphasis && !r.question) return xml.error(node, "a rule needs words, emphasis=\"true\" or question=\"true\"");
    rules.push_back(std::move(r));
  }
  return rules;
}

// ---- tts -------------------------------------------------------------------------------------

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
        const std::string spoken = escape(w.attribute("spoken").value());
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
          live = std::make_unique<speech::EventLipSync>(map->second, options, [&u, offset](const speech::VisemeSegment& s) {
            xml_node v = u.append_child("viseme");
            v.append_attribute("id") = s.viseme;
            v.append_attribute("start") = offset + s.start;
            v.append_attribute("end") = offset + s.end;
            v.append_attribute("phonemes") = s.phonemes.c_str();
          });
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

// ---- lipsync ---------------------------------------------------------------------------------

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
      for (const auto& s : track.segments) {
        xml_node v = u.append_child("viseme");
        v.append_attribute("id") = s.viseme;
        v.append_attribute("start") = s.start;
        v.append_attribute("end") = s.end;
        v.append_attribute("phonemes") = s.phonemes.c_str();
      }
    }
    return success();
  }

 private:
  std::map<std::string, speech::PhonemeMap> maps_;
  double fps_;
};

// ---- compile ---------------------------------------------------------------------------------

class CompileStage final : public NamedStage {
 public:
  CompileStage() : NamedStage("compile") {}

  Status process(Job& job) override {
    auto out = std::make_shared<pugi::xml_document>();
    xml_node protocol = out->append_child("control-protocol");
    protocol.append_attribute("version") = kControlProtocolVersion;
    protocol.append_attribute("audio-offset") = 0.0;
    double duration = 0.0;
    for (xml_node u : job.tree->child("performance").children("utterance")) {
      duration = std::max(duration, u.attribute("end").as_double());
      std::map<std::string, std::pair<double, double>> times;
      for (xml_node w : u.children("word")) {
        const double start = w.attribute("start").as_double(), end = w.attribute("end").as_double();
        times[w.attribute("id").value()] = {start, end};
        xml_node word = protocol.append_child("word");
        word.append_attribute("text") = w.attribute("text").value();
        word.append_attribute("start") = start;
        word.append_attribute("end") = end;
      }
      for (xml_node v : u.children("viseme")) protocol.append_copy(v);
      for (xml_node b : u.children("behaviour")) {
        const std::string type = b.attribute("type").value();
        auto at = [&](const char* a) { return times.count(b.attribute(a).value()) ? times[b.attribute(a).value()] : std::pair<double, double>{0.0, 0.0}; };
        if (type == "expression") {
          const double start = at("start").first, end = at("end").second;
          // Approach before the first word, peak on it, hold, relax after the last.
          xml_node e = protocol.append_child("expression");
          e.append_attribute("name") = b.attribute("name").value();
          e.append_attribute("intensity") = b.attribute("intensity").as_double(1.0);
          e.append_attribute("approach") = std::max(0.0, start - 0.25);
          e.append_attribute("peak") = start + 0.1;
          e.append_attribute("relax") = std::max(start + 0.1, end);
          e.append_attribute("end") = std::max(start + 0.1, end) + 0.35;
        } else if (type == "gesture") {
          const double stroke = at("stroke").first;
          xml_node g = protocol.append_child("gesture");
          g.append_attribute("function") = b.attribute("function").value();
          g.append_attribute("start") = std::max(0.0, stroke - 0.6);
          g.append_attribute("stroke") = stroke;
          g.append_attribute("end") = stroke + 0.8;
          if (b.attribute("intensity")) g.append_attribute("intensity") = b.attribute("intensity").as_double();
        } else if (type == "head") {
          const double start = at("start").first;
          xml_node h = protocol.append_child("head");
          h.append_attribute("action") = b.attribute("action").value();
          h.append_attribute("start") = start;
          h.append_attribute("end") = start + 0.7;
        } else if (type == "gaze") {
          xml_node g = protocol.append_child("gaze");
          g.append_attribute("target") = b.attribute("target").value();
          g.append_attribute("start") = at("start").first;
          g.append_attribute("end") = u.attribute("end").as_double();
        }
      }
    }
    protocol.append_attribute("duration") = duration;
    job.tree = out;
    return success();
  }
};

}  // namespace

Job scriptJob(std::string scriptText, std::string source) {
  Job job;
  job.script = std::move(scriptText);
  job.source = std::move(source);
  return job;
}

Job textJob(const std::string& text, const std::string& language) {
  return scriptJob("<script version=\"1\" lang=\"" + language + "\"><sentence>" + escape(text) + "</sentence></script>", "<text>");
}

Result<std::unique_ptr<PipelineStage>> makeParseStage(const StageContext& context, const pugi::xml_node&) {
  return std::unique_ptr<PipelineStage>(new ParseStage(context.readings));
}

Result<std::unique_ptr<PipelineStage>> makeRecommendStage(const StageContext& context, const pugi::xml_node&) {
  std::map<std::string, std::vector<Rule>> rules;
  for (const auto& [language, file] : context.behaviourRules) {
    AVATARA_TRY(loaded, loadRules(file));
    rules[language] = std::move(loaded);
  }
  return std::unique_ptr<PipelineStage>(new RecommendStage(std::move(rules)));
}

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

Result<std::unique_ptr<PipelineStage>> makeLipSyncStage(const StageContext& context, const pugi::xml_node&) {
  std::map<std::string, speech::PhonemeMap> maps;
  for (const auto& [language, file] : context.phonemeMaps) {
    AVATARA_TRY(map, speech::loadPhonemeMap(file));
    maps[language] = std::move(map);
  }
  return std::unique_ptr<PipelineStage>(new LipSyncStage(std::move(maps), context.framesPerSecond));
}

Result<std::unique_ptr<PipelineStage>> makeCompileStage(const StageContext&, const pugi::xml_node&) {
  return std::unique_ptr<PipelineStage>(new CompileStage());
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
