#include "runtime/pipeline/stages.h"

#include <map>
#include <sstream>

#include "runtime/core/xml_file.h"
#include "runtime/pipeline/stage_support.h"

namespace avatara::pipeline {

namespace {

using pugi::xml_node;

// A rule matches a word (words="no never", "不*" for every word that begins with 不), a run of
// words (phrases="good morning|see you"), an emphasised or questioned word; `except` lists
// words it must not take (不错 is praise), `at="start"` keeps it to the start of a sentence
// (greetings greet there; "right" nods there but not in "turn right"), and
// `in-tag-question="false"` keeps a negation out of a tag question ("doesn't it?").
struct Rule {
  std::vector<std::string> words;
  std::vector<std::vector<std::string>> phrases;
  std::vector<std::string> except;
  bool emphasis = false, question = false;
  bool atStart = false, inTagQuestion = true;
  std::string type, name, function, action;
  float intensity = 0.5f;
};

bool wordMatches(const std::string& pattern, const std::string& word) {
  if (pattern.size() > 1 && pattern.back() == '*') return word.size() >= pattern.size() - 1 && word.compare(0, pattern.size() - 1, pattern, 0, pattern.size() - 1) == 0;
  return pattern == word;
}

// Words written without spaces between them (Chinese) are matched in the text itself, not word
// by word: how a word list cuts 我不知道 (one entry) or 明天见 (two) does not change what it
// says. A pattern matches where it occurs (with at="start", only where the text begins) unless an
// excepted word covers the place; the behaviour goes on the word the match begins in.
bool unspaced(const std::string& pattern) {
  return std::any_of(pattern.begin(), pattern.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; });
}

std::vector<bool> matchesInText(const Rule& r, const std::vector<std::string>& texts) {
  std::string joined;
  std::vector<std::size_t> wordAt;  // byte of `joined` → word
  for (std::size_t i = 0; i < texts.size(); ++i) {
    joined += texts[i];
    wordAt.resize(joined.size(), i);
  }
  std::vector<bool> covered(joined.size(), false);
  for (const std::string& e : r.except)
    if (unspaced(e))
      for (std::size_t at = joined.find(e); at != std::string::npos; at = joined.find(e, at + 1))
        std::fill(covered.begin() + std::ptrdiff_t(at), covered.begin() + std::ptrdiff_t(at + e.size()), true);
  std::vector<bool> matched(texts.size(), false);
  for (const std::string& p : r.words) {
    if (!unspaced(p)) continue;
    const std::string stem = p.back() == '*' ? p.substr(0, p.size() - 1) : p;
    for (std::size_t at = joined.find(stem); at != std::string::npos; at = joined.find(stem, at + 1))
      if (!covered[at] && (!r.atStart || at == 0)) matched[wordAt[at]] = true;  // at="start": the text's first character
  }
  return matched;
}

bool isPronoun(const std::string& w) {
  static const char* kPronouns[] = {"it", "he", "she", "they", "you", "we", "i", "there", "that", "this"};
  return std::any_of(std::begin(kPronouns), std::end(kPronouns), [&](const char* p) { return w == p; });
}

// "..., doesn't it?", "..., isn't she?", "..., is it not?": a negative auxiliary and a pronoun
// closing a question after a comma ask for agreement; nobody shakes the head at them.
bool inTagQuestion(const std::vector<xml_node>& words, const std::vector<std::string>& texts, std::size_t i) {
  const auto endsWith = [&](std::size_t k, char c) {
    const std::string_view s = words[k].attribute("spoken").value();
    return !s.empty() && s.back() == c;
  };
  for (std::size_t start = i >= 2 ? i - 2 : 0; start <= i; ++start) {
    if (start == 0 || !endsWith(start - 1, ',')) continue;
    const std::size_t last = words.size() - 1;
    if (last < i || last - start > 2 || !words[last].attribute("question")) continue;
    bool pronoun = false;
    for (std::size_t k = start; k <= last; ++k) pronoun = pronoun || isPronoun(texts[k]);
    if (pronoun) return true;
  }
  return false;
}

class RecommendStage final : public NamedStage {
 public:
  explicit RecommendStage(std::map<std::string, std::vector<Rule>> rules) : NamedStage("recommend"), rules_(std::move(rules)) {}

  Status process(Job& job) override {
    // A BML block says what the avatar does, as a behaviour planner decided it: nothing is added.
    if (std::string_view(job.tree->child("performance").attribute("timing").value()) == "bml") return success();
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
      std::vector<std::string> texts;
      for (xml_node w : words) texts.push_back(toLower(w.attribute("text").value()));
      // The sentence's first word: where greetings and answers stand (none in an utterance that
      // goes on with a sentence in another language).
      const std::size_t sentenceStart = u.attribute("continues") ? words.size() : 0;
      std::vector<std::vector<bool>> inText;
      for (const Rule& r : it->second) inText.push_back(matchesInText(r, texts));
      for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string id = words[i].attribute("id").value();
        const std::string& text = texts[i];
        for (std::size_t k = 0; k < it->second.size(); ++k) {
          const Rule& r = it->second[k];
          if (r.atStart && i != sentenceStart) continue;
          if (std::find(r.except.begin(), r.except.end(), text) != r.except.end()) continue;
          bool matches = inText[k][i] ||
                         std::any_of(r.words.begin(), r.words.end(), [&](const std::string& p) { return !unspaced(p) && wordMatches(p, text); }) ||
                         (r.emphasis && words[i].attribute("emphasis")) || (r.question && words[i].attribute("question"));
          for (const auto& phrase : r.phrases) {
            if (matches || i + phrase.size() > words.size()) continue;
            matches = std::equal(phrase.begin(), phrase.end(), texts.begin() + std::ptrdiff_t(i));
          }
          if (!matches) continue;
          if (!r.inTagQuestion && inTagQuestion(words, texts, i)) continue;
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
    AVATARA_CHECK(xml.allowAttributes(
        node, {"words", "phrases", "except", "at", "in-tag-question", "emphasis", "question", "behaviour", "name", "function", "action", "intensity"}));
    Rule r;
    std::istringstream words(node.attribute("words").value());
    for (std::string w; words >> w;) r.words.push_back(toLower(w));
    std::istringstream except(node.attribute("except").value());
    for (std::string w; except >> w;) r.except.push_back(toLower(w));
    std::istringstream phrases(node.attribute("phrases").value());
    for (std::string p; std::getline(phrases, p, '|');) {
      std::istringstream tokens(p);
      std::vector<std::string> phrase;
      for (std::string w; tokens >> w;) phrase.push_back(toLower(w));
      if (!phrase.empty()) r.phrases.push_back(std::move(phrase));
    }
    const std::string at = xml.text(node, "at", "anywhere");
    if (at != "start" && at != "anywhere") return xml.error(node, "attribute 'at' must be start or anywhere, got '" + at + "'");
    r.atStart = at == "start";
    const std::string tag = xml.text(node, "in-tag-question", "true");
    if (tag != "true" && tag != "false") return xml.error(node, "attribute 'in-tag-question' must be true or false, got '" + tag + "'");
    r.inTagQuestion = tag == "true";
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
    if (r.words.empty() && r.phrases.empty() && !r.emphasis && !r.question)
      return xml.error(node, "a rule needs words, phrases, emphasis=\"true\" or question=\"true\"");
    rules.push_back(std::move(r));
  }
  return rules;
}

}  // namespace

Result<std::unique_ptr<PipelineStage>> makeRecommendStage(const StageContext& context, const pugi::xml_node&) {
  std::map<std::string, std::vector<Rule>> rules;
  for (const auto& [language, file] : context.behaviourRules) {
    AVATARA_TRY(loaded, loadRules(file));
    rules[language] = std::move(loaded);
  }
  return std::unique_ptr<PipelineStage>(new RecommendStage(std::move(rules)));
}

}  // namespace avatara::pipeline
