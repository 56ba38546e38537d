#include "runtime/pipeline/stages.h"

#include <map>
#include <sstream>

#include "runtime/core/limits.h"
#include "runtime/core/nearest_names.h"
#include "runtime/core/number.h"
#include "runtime/core/utf8.h"
#include "runtime/core/xml_file.h"
#include "runtime/speech/mandarin_reader.h"
#include "runtime/pipeline/bml_lexemes.h"
#include "runtime/pipeline/bml_reader.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/stage_support.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

class ParseStage final : public NamedStage, private bml::SpeechWriter {
 public:
  ParseStage(std::map<std::string, speech::ReadingFiles> readings, std::shared_ptr<const speech::ScriptConverter> scripts,
             std::vector<std::string> expressions, std::vector<std::string> functions, bool playsRecordings)
      : NamedStage("parse"),
        playsRecordings_(playsRecordings),
        readings_(std::move(readings)),
        scripts_(std::move(scripts)),
        expressions_(std::move(expressions)),
        functions_(std::move(functions)) {}

  Status process(Job& job) override {
    AVATARA_TRY(xml, XmlFile::parse(job.script, job.source));
    xml_ = &xml;
    job_ = &job;
    out_ = std::make_shared<pugi::xml_document>();
    performance_ = out_->append_child("performance");
    performance_.append_attribute("version") = 1;
    performance_.append_attribute("source") = job.source.c_str();
    words_ = sentenceStart_ = 0;
    const xml_node root = xml.root();
    const std::string_view kind = bml::localName(root.name());
    if (kind == "script") AVATARA_CHECK(readScript(root));
    else if (kind == "bml" || kind == "act") AVATARA_CHECK(bml::readBml(xml, root, performance_, *this, {expressions_, functions_, playsRecordings_, std::filesystem::path(job.source).parent_path()}));
    else return xml.error(root, "the root element must be <script>, <bml> or SmartBody's <act> of <bml> blocks");
    job.tree = out_;
    xml_ = nullptr;
    return success();
  }

 private:
  struct Pending {
    xml_node behaviour;
    const char* attribute;
  };
  bool playsRecordings_;  // the pipeline has a RecordingReader
  std::map<std::string, speech::ReadingFiles> readings_;  // language → reading dictionaries
  std::shared_ptr<const speech::ScriptConverter> scripts_;
  std::vector<std::string> expressions_;  // the face's, to check names against (empty: unchecked)
  std::vector<std::string> functions_;    // gesture functions likewise
  std::shared_ptr<speech::MandarinReader> mandarin_;       // loaded when first needed
  bool mandarinFailed_ = false;

  // `token` is what the voice is given ("hao3?"), `text` the word as written when it differs
  // (好).
  xml_node addWord(const std::string& token, bool emphasis, const std::string& text = {}) {
    // Past the sentence limit words are only counted (the sentence is refused when it ends),
    // so a 16 MB text node costs a pass over it, not a tree of millions of words.
    if (words_ - sentenceStart_ >= limits::kMaxWordsPerSentence) {
      ++words_;
      return {};
    }
    xml_node word = utterance_.append_child("word");
    const std::string id = "w" + std::to_string(words_++);
    word.append_attribute("id") = id.c_str();
    word.append_attribute("text") = (text.empty() ? bareWord(token) : text).c_str();
    word.append_attribute("spoken") = token.c_str();
    if (emphasis) word.append_attribute("emphasis") = 1;
    if (!token.empty() && token.back() == '?') word.append_attribute("question") = 1;
    for (Pending& p : pending_) p.behaviour.append_attribute(p.attribute) = id.c_str();
    pending_.clear();
    lastWord_ = id;
    return word;
  }

  // "line:column" of byte `offset` of a text node's value: in the script, or in the plain text
  // a textJob wraps (its one text node is that text, unescaped).
  std::string positionIn(const xml_node& node, const std::string& value, std::size_t offset) const {
    if (!job_->plainText) return xml_->positionIn(node, offset);
    const utf8::LineColumn at = utf8::lineColumn(value, offset);
    return std::to_string(at.line) + ":" + std::to_string(at.column);
  }

  // A name the face or the motion database does not know shows nothing: say so where it is
  // written.
  void checkName(const xml_node& node, const std::string& name, const std::vector<std::string>& known, const char* what,
                 const char* consequence) {
    if (known.empty() || std::find(known.begin(), known.end(), name) != known.end()) return;
    warn(node, std::string("unknown ") + what + " '" + name + "'" + didYouMean(name, known) + "; " + consequence);
  }
  void checkExpression(const xml_node& node, const std::string& name) {
    checkName(node, name, expressions_, "expression", "the face will not show it");
  }
  void checkFunction(const xml_node& node, const std::string& name) {
    checkName(node, name, functions_, "gesture function", "no gesture will be made for it");
  }

  const speech::MandarinReader* mandarin(const xml_node& node) {
    if (mandarin_ || mandarinFailed_) return mandarin_.get();
    auto files = readings_.find("zh");
    if (files == readings_.end()) {
      warn(node, "Chinese characters need a <reading language=\"zh\"> dictionary in the avatar description; skipped");
      mandarinFailed_ = true;
      return nullptr;
    }
    auto loaded = speech::MandarinReader::load(files->second, scripts_);
    if (!loaded) {
      warn(node, loaded.error().message);
      mandarinFailed_ = true;
      return nullptr;
    }
    mandarin_ = std::make_shared<speech::MandarinReader>(std::move(*loaded));
    return mandarin_.get();
  }

  // Words go to an utterance of their language: a sentence that changes language goes on in a
  // new utterance, spoken with that language's voice and lip-synced with its phoneme map.
  void speakIn(const std::string& language) {
    if (utterance_.attribute("lang").value() == language) return;
    if (!utterance_.child("word")) {
      utterance_.attribute("lang") = language.c_str();
      return;
    }
    const std::string last = lastWord_;
    newUtterance(language);
    utterance_.append_attribute("continues") = 1;  // the same sentence, in another language
    lastWord_ = last;  // behaviours still open run on across the change
  }

  // Tone-numbered pinyin ("hao3", "ma5?"), which the Mandarin voice reads as Mandarin.
  static bool isPinyin(const std::string& token) {
    const std::string w = bareWord(token);
    if (w.size() < 2 || w.back() < '1' || w.back() > '5') return false;
    return std::all_of(w.begin(), w.end() - 1, [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == ':'; });
  }

  static bool hasLetters(const std::string& text) {
    return std::any_of(text.begin(), text.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); });
  }

  // Latin text: in a Mandarin sentence, words other than pinyin are English ("Hello 你好").
  void addTokens(const std::string& text, bool emphasis) {
    std::istringstream tokens(text);
    std::string token;
    while (tokens >> token) {
      if (bareWord(token).empty()) continue;
      if (std::string_view(utterance_.attribute("lang").value()) == "zh" && hasLetters(token) && !isPinyin(token))
        speakIn("en");
      else if (sentenceLanguage_ == "zh" && isPinyin(token))
        speakIn("zh");
      addWord(token, emphasis);
    }
  }

  // Text of a Mandarin utterance written in Chinese characters is read as pinyin first: that
  // is what the Mandarin voice pronounces and what visemes are made from. Each word keeps its
  // characters as its text (今天, spoken "jin1 tian1"), which is what behaviour rules match.
  // Chinese characters in an English sentence are Mandarin too (a user who forgot --lang zh).
  void addText(const xml_node& node, const std::string& raw, bool emphasis) {
    if (!speech::MandarinReader::hasHan(raw)) {
      addTokens(raw, emphasis);
      return;
    }
    const speech::MandarinReader* reader = mandarin(node);
    if (!reader) return;
    const speech::MandarinReading reading = reader->read(raw);
    for (const speech::UnreadCharacter& c : reading.unread)
      job_->warnings.push_back(job_->source + ":" + positionIn(node, raw, c.offset) + ": the Chinese character '" + c.character +
                               "' has no reading in the dictionary; skipped");
    xml_node previous;
    for (const speech::ReadToken& t : reading.tokens) {
      switch (t.kind) {
        case speech::ReadToken::Kind::Word:
          speakIn("zh");
          if (!t.pinyin.empty()) previous = addWord(t.pinyin, emphasis, t.text);
          break;
        case speech::ReadToken::Kind::Number:  // said in the language around it
          if (std::string_view(utterance_.attribute("lang").value()) == "zh") {
            previous = addWord(t.pinyin, emphasis, t.text);
          } else {
            addTokens(t.text, emphasis);
            previous = {};
          }
          break;
        case speech::ReadToken::Kind::Punctuation:
          // "hao3?" as one would type it: the voice pauses and questions rise.
          if (previous) {
            previous.attribute("spoken") = (std::string(previous.attribute("spoken").value()) + t.pinyin).c_str();
            if (t.pinyin == "?" && !previous.attribute("question")) previous.append_attribute("question") = 1;
          }
          break;
        case speech::ReadToken::Kind::Other:
          addTokens(t.text, emphasis);
          previous = utterance_.last_child();
          if (std::string_view(previous.name()) != "word") previous = {};
          break;
      }
    }
  }

  xml_node behaviour(const char* type) {
    xml_node b = utterance_.append_child("behaviour");
    b.append_attribute("type") = type;
    return b;
  }

  // A pause's length: ms="300", or SSML's time="300ms" / time="0.3s" (a bare number is
  // milliseconds); at most limits::kMaxPauseSeconds.
  Result<int> pauseMilliseconds(const xml_node& node) {
    constexpr double kMaxMs = limits::kMaxPauseSeconds * 1000.0;
    if (node.attribute("ms") || !node.attribute("time")) {
      AVATARA_TRY(ms, xml_->number(node, "ms", 0.0, kMaxMs, 300.0f));
      return int(std::lround(ms));
    }
    std::string_view text = node.attribute("time").value();
    double scale = 1.0;
    if (text.size() > 2 && text.substr(text.size() - 2) == "ms") text.remove_suffix(2);
    else if (text.size() > 1 && text.back() == 's') text.remove_suffix(1), scale = 1000.0;
    double value = 0;
    if (!parseNumber(text, value) || value < 0 || value * scale > kMaxMs)
      return xml_->error(node, std::string("attribute 'time' must be a duration of 0 to ") + std::to_string(int(limits::kMaxPauseSeconds)) +
                                   " s (\"300ms\", \"0.3s\"), got '" + node.attribute("time").value() + "'");
    return int(std::lround(value * scale));
  }

  // A sentence is one breath group for the voice and the schedule; a longer one is refused
  // rather than synthesised for minutes.
  Status checkSentenceLength(const xml_node& node, std::size_t words) const {
    if (words <= limits::kMaxWordsPerSentence) return success();
    return xml_->error(node, "has " + std::to_string(words) + " words; a sentence may have at most " +
                                 std::to_string(limits::kMaxWordsPerSentence) + " (cut it into sentences; docs/limits.md)");
  }

  // Mixed content of a <sentence>: words, and tags around or between them.
  Status walk(const xml_node& node, bool emphasis) {
    for (xml_node child : node.children()) {
      if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
        addText(child, child.value(), emphasis);
        continue;
      }
      if (child.type() != pugi::node_element) continue;
      const std::string name = child.name();
      if (name == "emphasis") {
        AVATARA_CHECK(walk(child, true));
      } else if (name == "pause" || name == "break") {
        AVATARA_TRY(ms, pauseMilliseconds(child));
        xml_node pause = utterance_.append_child("pause");
        pause.append_attribute("after") = lastWord_.c_str();
        pause.append_attribute("ms") = ms;
      } else if (name == "expression") {
        checkExpression(child, child.attribute("name").value());
        AVATARA_TRY(intensity, xml_->number(child, "intensity", 0.0, limits::kMaxIntensity, 1.0f));
        xml_node b = behaviour("expression");
        b.append_attribute("name") = child.attribute("name").value();
        b.append_attribute("intensity") = intensity;
        pending_.push_back({b, "start"});
        AVATARA_CHECK(walk(child, emphasis));
        if (b.attribute("start")) b.append_attribute("end") = lastWord_.c_str();
        else utterance_.remove_child(b);
        pending_.erase(std::remove_if(pending_.begin(), pending_.end(), [&](auto& p) { return p.behaviour == b; }), pending_.end());
      } else if (name == "gesture") {
        checkFunction(child, child.attribute("function").value());
        xml_node b = behaviour("gesture");
        b.append_attribute("function") = child.attribute("function").value();
        if (child.attribute("intensity")) {
          AVATARA_TRY(intensity, xml_->number(child, "intensity", 0.0, 1.0));
          b.append_attribute("intensity") = intensity;
        }
        pending_.push_back({b, "stroke"});
        AVATARA_CHECK(walk(child, emphasis));
      } else if (name == "head") {
        const std::string action = child.attribute("action").value();
        if (!headShape(action))
          warn(child, "unknown head action '" + action + "'" + didYouMean(action, bml::headActions()) + "; the head will not move");
        xml_node b = behaviour("head");
        b.append_attribute("action") = action.c_str();
        pending_.push_back({b, "start"});
        AVATARA_CHECK(walk(child, emphasis));
      } else if (name == "gaze") {
        if (!bml::knownGazeTarget(child.attribute("target").value()))
          warn(child, "unknown gaze target '" + std::string(child.attribute("target").value()) +
                          "' (addressee, camera, left, up-right...); the eyes stay on the addressee");
        xml_node b = behaviour("gaze");
        b.append_attribute("target") = toLower(child.attribute("target").value()).c_str();
        pending_.push_back({b, "start"});
        AVATARA_CHECK(walk(child, emphasis));
      } else {
        warn(child, "unknown element <" + name + "> skipped (its text is spoken)");
        AVATARA_CHECK(walk(child, emphasis));
      }
    }
    return success();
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
    AVATARA_CHECK(xml_->allowAttributes(root, {"version", "lang", "blinks", "life"}));
    const std::string language = xml_->text(root, "lang", "en");
    for (const char* layer : {"blinks", "life"}) {
      const std::string value = xml_->text(root, layer, "on");
      if (value != "on" && value != "off") return xml_->error(root, std::string("attribute '") + layer + "' must be on or off, got '" + value + "'");
      performance_.append_attribute(layer) = value.c_str();
    }
    std::size_t sentences = 0;
    for (xml_node child : root.children()) {
      if (child.type() != pugi::node_element) continue;
      if (std::string_view(child.name()) != "sentence") {
        warn(child, std::string("unknown element <") + child.name() + "> skipped (expected <sentence>)");
        continue;
      }
      const std::string lang = xml_->text(child, "lang", language);
      if (lang != "en" && lang != "zh") return xml_->error(child, "attribute 'lang' must be en or zh, got '" + lang + "'");
      if (++sentences > limits::kMaxSentences)
        return xml_->error(child, "more than " + std::to_string(limits::kMaxSentences) + " sentences in one script (docs/limits.md)");
      newUtterance(lang);
      sentenceLanguage_ = lang;
      sentenceStart_ = words_;
      AVATARA_CHECK(walk(child, false));
      AVATARA_CHECK(checkSentenceLength(child, words_ - sentenceStart_));
      closeUtterance();
    }
    return success();
  }

  // bml::SpeechWriter: each <speech> an utterance of its own.
  // A BML file's speeches are one breath group for the limit, as its one block used to be.
  xml_node beginSpeech(const std::string& language) override {
    sentenceLanguage_ = language;
    return newUtterance(language);
  }
  void speak(const xml_node& text, const std::string& value) override { addText(text, value, false); }
  Status endSpeech(const xml_node& speech) override {
    if (words_ <= limits::kMaxWordsPerSentence) return success();
    return xml_->error(speech, "brings the file's speech to " + std::to_string(words_) + " words; the speeches of a BML file may have at most " +
                                   std::to_string(limits::kMaxWordsPerSentence) + " together (docs/limits.md)");
  }
  std::size_t wordsSpoken() const override { return words_; }
  void warn(const xml_node& node, const std::string& what) override {
    job_->warnings.push_back(job_->source + ":" + std::to_string(xml_->lineOf(node)) + ":" +
                             std::to_string(xml_->columnOf(node)) + ": " + what);
  }

  const XmlFile* xml_ = nullptr;
  Job* job_ = nullptr;
  std::shared_ptr<pugi::xml_document> out_;
  xml_node performance_, utterance_;
  std::size_t words_ = 0, utterances_ = 0;
  std::size_t sentenceStart_ = 0;  // words_ when the current sentence began
  std::string sentenceLanguage_;  // the language the sentence was given in
  std::string lastWord_;
  std::vector<Pending> pending_;
};

}  // namespace

Result<std::unique_ptr<PipelineStage>> makeParseStage(const StageContext& context, const pugi::xml_node&) {
  return std::unique_ptr<PipelineStage>(
      new ParseStage(context.readings, context.chineseScripts, context.expressions, context.gestureFunctions, bool(context.recordings)));
}

}  // namespace avatara::pipeline
