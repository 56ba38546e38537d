#include "dialogue/recipes.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include <pugixml.hpp>

#include "dialogue/utterance.h"
#include "runtime/core/text.h"
#include "runtime/core/utf8.h"
#include "runtime/core/xml_file.h"
#include "runtime/core/xml_text.h"

namespace avatara::dialogue {

const Step* Recipe::step(const std::string& stepId) const {
  for (const Step& s : steps)
    if (s.id == stepId) return &s;
  return nullptr;
}

const Intent* RecipeSet::intent(const std::string& intentId) const {
  for (const Intent& i : intents)
    if (i.id == intentId) return &i;
  return nullptr;
}

bool RecipeSet::isStopword(const std::string& token) const {
  return std::binary_search(stopwords.begin(), stopwords.end(), token);
}

const RecipeSet* RecipeBook::language(const std::string& code) const {
  const auto found = languages.find(code);
  return found == languages.end() ? nullptr : &found->second;
}

bool isScriptElement(std::string_view name) {
  static const std::set<std::string_view> known{"sentence", "emphasis", "pause", "break", "expression", "gesture", "head", "gaze"};
  return known.count(name) > 0;
}

namespace {

const std::set<std::string_view> kMoments{"arrive", "leave", "fallback", "clarify", "abandon"};

// "open, opening hours, 开门、营业" → phrases, and each as written (trimmed).
std::vector<Phrase> phraseList(std::string_view text, const std::string& language, std::vector<std::string>* written = nullptr) {
  std::vector<Phrase> phrases;
  std::string current;
  const auto flush = [&] {
    Phrase p = tokenTexts(current, language);
    if (!p.empty()) {
      phrases.push_back(std::move(p));
      if (written) written->emplace_back(trimmed(current));
    }
    current.clear();
  };
  for (std::size_t i = 0; i < text.size();) {
    const utf8::CodePoint cp = utf8::decode(text, i);
    if (cp.value == ',' || cp.value == 0x3001 || cp.value == 0xFF0C || cp.value == ';' || cp.value == '\n') flush();
    else current.append(text.substr(i, cp.length));
    i += cp.length;
  }
  flush();
  return phrases;
}

class Reader {
 public:
  explicit Reader(const XmlFile& xml) : xml_(xml) {}

  Result<RecipeSet> read() {
    const pugi::xml_node root = xml_.root();
    if (std::string_view(root.name()) != "recipes")
      return xml_.error(root, "expected a <recipes> file (docs/dialogue.md), found " + describe(root));
    AVATARA_CHECK(xml_.allowAttributes(root, {"version", "lang", "name"}));
    AVATARA_CHECK(xml_.allowChildren(root, {"stopwords", "synonyms", "slot", "moment", "intent", "recipe"}));
    if (std::string(root.attribute("version").as_string("1")) != "1")
      return xml_.error(root, "attribute 'version' must be 1, got '" + std::string(root.attribute("version").value()) + "'");
    AVATARA_TRY(language, xml_.text(root, "lang"));
    set_.language = language;
    set_.file = xml_.path();
    set_.name = root.attribute("name").as_string();

    // Vocabulary first: patterns refer to it.
    for (pugi::xml_node n : root.children("stopwords"))
      for (std::string& t : tokenTexts(n.text().get(), language)) set_.stopwords.push_back(std::move(t));
    std::sort(set_.stopwords.begin(), set_.stopwords.end());
    for (pugi::xml_node n : root.children("synonyms")) AVATARA_CHECK(readSynonyms(n));
    for (pugi::xml_node n : root.children("slot")) AVATARA_CHECK(readSlot(n));
    for (pugi::xml_node n : root.children("moment")) AVATARA_CHECK(readMoment(n));
    for (pugi::xml_node n : root.children("recipe")) AVATARA_CHECK(readRecipe(n));
    for (pugi::xml_node n : root.children("intent")) AVATARA_CHECK(readIntent(n));
    AVATARA_CHECK(checkReferences(root));
    return std::move(set_);
  }

 private:
  Status unique(std::set<std::string>& seen, const pugi::xml_node& node, const std::string& id, const char* what) {
    if (id.empty()) return xml_.error(node, std::string("a ") + what + " needs a non-empty id");
    if (!seen.insert(id).second) return xml_.error(node, std::string("a second ") + what + " with id '" + id + "'");
    return success();
  }

  Status readSynonyms(const pugi::xml_node& node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id"}));
    const std::string id = node.attribute("id").as_string();
    AVATARA_CHECK(unique(synonymIds_, node, id, "<synonyms>"));
    auto phrases = phraseList(node.text().get(), set_.language, &set_.synonymsWritten[id]);
    if (phrases.empty()) return xml_.error(node, "<synonyms id=\"" + id + "\"> lists no words (comma-separated phrases)");
    set_.synonyms[id] = std::move(phrases);
    return success();
  }

  Status readSlot(const pugi::xml_node& node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id", "type", "digits", "say"}));
    AVATARA_CHECK(xml_.allowChildren(node, {"value"}));
    Slot slot;
    slot.id = node.attribute("id").as_string();
    AVATARA_CHECK(unique(slotIds_, node, slot.id, "<slot>"));
    const std::string type = node.attribute("type").as_string("list");
    if (type == "number") {
      slot.kind = Slot::Kind::Number;
      const std::string digits = node.attribute("digits").as_string("1-18");
      int lo = 0, hi = 0;
      char dash = 0;
      std::istringstream in(digits);
      if (!(in >> lo >> dash >> hi) || dash != '-' || lo < 1 || hi < lo || hi > 40)
        return xml_.error(node, "attribute 'digits' must be a range like 8-14 (1..40), got '" + digits + "'");
      slot.minDigits = lo, slot.maxDigits = hi;
      const std::string say = node.attribute("say").as_string("number");
      if (say != "number" && say != "digits") return xml_.error(node, "attribute 'say' must be number or digits, got '" + say + "'");
      slot.sayDigits = say == "digits";
      if (node.child("value")) return xml_.error(node.child("value"), "a number slot has no <value> list");
    } else if (type == "list") {
      std::set<std::string> values;
      for (pugi::xml_node v : node.children("value")) {
        AVATARA_CHECK(xml_.allowAttributes(v, {"id", "say"}));
        SlotValue value;
        value.id = v.attribute("id").as_string();
        AVATARA_CHECK(unique(values, v, value.id, "<value>"));
        value.say = v.attribute("say").as_string(value.id.c_str());
        value.phrases = phraseList(v.text().get(), set_.language, &value.written);
        if (value.phrases.empty()) return xml_.error(v, "<value id=\"" + value.id + "\"> lists no words");
        slot.values.push_back(std::move(value));
      }
      if (slot.values.empty()) return xml_.error(node, "<slot id=\"" + slot.id + "\"> has no <value>");
    } else {
      return xml_.error(node, "attribute 'type' must be list or number, got '" + type + "'");
    }
    set_.slotTypes[slot.id] = std::move(slot);
    return success();
  }

  // Pattern syntax: words in order; (a|b c) one of; [x] optional; ~name a synonym set; {name} a slot.
  Result<Pattern> readPattern(const pugi::xml_node& node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {}));
    Pattern pattern;
    pattern.text = std::string(trimmed(node.text().get()));
    pattern.line = xml_.lineOf(node);
    const std::string& s = pattern.text;
    const auto bad = [&](const std::string& what) { return xml_.error(node, "pattern '" + s + "': " + what); };
    std::size_t i = 0;
    const auto readTerm = [&](bool optional) -> Result<std::vector<Term>> {
      std::vector<Term> terms;
      if (s[i] == '(') {
        const std::size_t close = s.find(')', i);
        if (close == std::string::npos) return bad("'(' without ')'");
        Term t;
        t.optional = optional;
        std::string inside = s.substr(i + 1, close - i - 1);
        std::size_t from = 0;
        while (from <= inside.size()) {
          const std::size_t bar = std::min(inside.find('|', from), inside.size());
          Phrase p = tokenTexts(inside.substr(from, bar - from), set_.language);
          if (p.empty()) return bad("an empty alternative in '(" + inside + ")'");
          t.alternatives.push_back(std::move(p));
          t.written.emplace_back(trimmed(inside.substr(from, bar - from)));
          from = bar + 1;
        }
        terms.push_back(std::move(t));
        i = close + 1;
      } else if (s[i] == '~' || s[i] == '{') {
        const bool slot = s[i] == '{';
        std::size_t end = slot ? s.find('}', i) : s.find_first_of(" \t\n]()[{}~", i + 1);
        if (slot && end == std::string::npos) return bad("'{' without '}'");
        if (end == std::string::npos) end = s.size();
        const std::string name = s.substr(i + 1, end - i - 1);
        Term t;
        t.optional = optional;
        if (slot) {
          if (name != "title" && !set_.slotTypes.count(name)) return bad("no <slot id=\"" + name + "\"> in this file");
          t.slot = name;
        } else {
          const auto found = set_.synonyms.find(name);
          if (found == set_.synonyms.end()) return bad("no <synonyms id=\"" + name + "\"> in this file");
          t.alternatives = found->second;
          t.written = set_.synonymsWritten.at(name);
        }
        terms.push_back(std::move(t));
        i = slot ? end + 1 : end;
      } else {
        // A plain word: in English one token, in Chinese its characters standing together.
        const std::size_t end = std::min(s.find_first_of(" \t\n()[]{}~", i), s.size());
        const std::string word = s.substr(i, end - i);
        Phrase p = tokenTexts(word, set_.language);
        i = end;
        if (set_.language == "zh" || p.size() <= 1) {
          if (!p.empty()) terms.push_back({{p}, {word}, "", optional});
        } else {
          // "e-mail" is two tokens in order, each a term.
          for (std::string& token : p) terms.push_back({{{token}}, {token}, "", optional});
        }
      }
      return terms;
    };
    while (i < s.size()) {
      if (std::isspace(static_cast<unsigned char>(s[i]))) {
        ++i;
        continue;
      }
      if (s[i] == ')' || s[i] == ']' || s[i] == '}') return bad(std::string("a stray '") + s[i] + "'");
      if (s[i] == '[') {
        const std::size_t close = s.find(']', i);
        if (close == std::string::npos) return bad("'[' without ']'");
        const std::string whole = s;
        // The optional part is read as terms of its own, each optional.
        std::size_t end = close;
        ++i;
        while (i < end) {
          if (std::isspace(static_cast<unsigned char>(s[i]))) {
            ++i;
            continue;
          }
          AVATARA_TRY(terms, readTerm(true));
          for (Term& t : terms) pattern.terms.push_back(std::move(t));
          if (i > end) return bad("a group that runs past ']'");
        }
        i = end + 1;
        continue;
      }
      AVATARA_TRY(terms, readTerm(false));
      for (Term& t : terms) pattern.terms.push_back(std::move(t));
    }
    if (std::none_of(pattern.terms.begin(), pattern.terms.end(), [](const Term& t) { return !t.optional; }))
      return bad("a pattern needs at least one word that is not optional");
    return pattern;
  }

  // The element's content as sentences of script markup: its <sentence> children as they are,
  // or inline text and markup cut after each sentence's end (. ? ! 。 ？ ！).
  Result<std::string> readMarkup(const pugi::xml_node& node) {
    for (const pugi::xpath_node& d : node.select_nodes(".//*")) {
      const pugi::xml_node e = d.node();
      if (!isScriptElement(e.name()))
        return xml_.error(e, "not script markup; an answer holds text with <sentence>, <emphasis>, <pause>, <expression>, "
                                 "<gesture>, <head> and <gaze> (docs/script.md)");
    }
    AVATARA_CHECK(checkSlotReferences(node));
    bool sentences = false, inline_ = false;
    for (pugi::xml_node c : node.children()) {
      if (c.type() == pugi::node_element && std::string_view(c.name()) == "sentence") sentences = true;
      else if (c.type() == pugi::node_element || !trimmed(c.value()).empty()) inline_ = true;
    }
    if (sentences && inline_)
      return xml_.error(node, "mixes <sentence> elements with text outside them; write all of it in sentences, or none");
    std::string markup;
    if (sentences) {
      for (pugi::xml_node c : node.children("sentence")) markup += raw(c);
      return markup;
    }
    std::string current;
    const auto flush = [&] {
      if (!trimmed(current).empty()) markup += "<sentence>" + std::string(trimmed(current)) + "</sentence>";
      current.clear();
    };
    for (pugi::xml_node c : node.children()) {
      if (c.type() != pugi::node_pcdata && c.type() != pugi::node_cdata) {
        if (c.type() == pugi::node_element) current += raw(c);
        continue;
      }
      const std::string text = c.value();
      std::size_t from = 0;
      for (std::size_t i = 0; i < text.size();) {
        const utf8::CodePoint cp = utf8::decode(text, i);
        i += cp.length;
        const bool wide = cp.value == 0x3002 || cp.value == 0xFF1F || cp.value == 0xFF01;
        const bool narrow = cp.value == '.' || cp.value == '?' || cp.value == '!';
        // "9.30" and "St." inside a word do not end a sentence: a narrow stop needs a space after it.
        if (wide || (narrow && (i == text.size() || std::isspace(static_cast<unsigned char>(text[i]))))) {
          current += xml_text::escape(text.substr(from, i - from));
          from = i;
          flush();
        }
      }
      current += xml_text::escape(text.substr(from));
    }
    flush();
    if (markup.empty()) return xml_.error(node, "says nothing");
    return markup;
  }

  static std::string raw(const pugi::xml_node& node) {
    std::ostringstream out;
    node.print(out, "", pugi::format_raw | pugi::format_no_declaration);
    return out.str();
  }

  Status checkSlotReferences(const pugi::xml_node& node) {
    for (const pugi::xpath_node& d : node.select_nodes(".//text()")) {
      const std::string text = d.node().value();
      for (std::size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
        const std::size_t close = text.find('}', open);
        if (close == std::string::npos) return xml_.error(node, "'{' without '}' in \"" + text + "\"");
        const std::string name = text.substr(open + 1, close - open - 1);
        if (name != "title" && !set_.slotTypes.count(name)) return xml_.error(node, "says {" + name + "}, but there is no <slot id=\"" + name + "\">");
      }
    }
    return success();
  }

  Result<Answer> readAnswer(const pugi::xml_node& node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"if"}));
    Answer a;
    a.line = xml_.lineOf(node);
    const std::string condition = node.attribute("if").as_string();
    if (!condition.empty()) {
      const std::size_t eq = condition.find('=');
      a.conditionSlot = condition.substr(0, eq);
      if (eq != std::string::npos) a.conditionValue = condition.substr(eq + 1);
      const auto slot = set_.slotTypes.find(a.conditionSlot);
      if (slot == set_.slotTypes.end()) return xml_.error(node, "if=\"" + condition + "\" names no <slot>");
      if (!a.conditionValue.empty() && slot->second.kind == Slot::Kind::List &&
          std::none_of(slot->second.values.begin(), slot->second.values.end(), [&](const SlotValue& v) { return v.id == a.conditionValue; }))
        return xml_.error(node, "if=\"" + condition + "\": slot '" + a.conditionSlot + "' has no value '" + a.conditionValue + "'");
    }
    AVATARA_TRY(markup, readMarkup(node));
    a.markup = std::move(markup);
    return a;
  }

  Status readMoment(const pugi::xml_node& node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id"}));
    AVATARA_CHECK(xml_.allowChildren(node, {"answer"}));
    const std::string id = node.attribute("id").as_string();
    if (!kMoments.count(id)) return xml_.error(node, "attribute 'id' must be arrive, leave, fallback, clarify or abandon, got '" + id + "'");
    AVATARA_CHECK(unique(momentIds_, node, id, "<moment>"));
    auto& answers = set_.moments.answers[id];
    for (pugi::xml_node a : node.children("answer")) {
      AVATARA_TRY(answer, readAnswer(a));
      answers.push_back(std::move(answer));
    }
    if (answers.empty()) return xml_.error(node, "<moment id=\"" + id + "\"> has no <answer>");
    return success();
  }

  Status readIntent(const pugi::xml_node& node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id", "title", "topic", "recipe", "follow-up", "closes"}));
    AVATARA_CHECK(xml_.allowChildren(node, {"pattern", "answer"}));
    Intent intent;
    intent.id = node.attribute("id").as_string();
    AVATARA_CHECK(unique(intentIds_, node, intent.id, "<intent>"));
    intent.title = node.attribute("title").as_string(intent.id.c_str());
    intent.topic = node.attribute("topic").as_string(intent.id.c_str());
    intent.recipe = node.attribute("recipe").as_string();
    intent.followUp = std::string(node.attribute("follow-up").as_string("yes")) != "no";
    intent.closes = std::string(node.attribute("closes").as_string("no")) == "yes";
    intent.line = xml_.lineOf(node);
    for (pugi::xml_node p : node.children("pattern")) {
      AVATARA_TRY(pattern, readPattern(p));
      intent.patterns.push_back(std::move(pattern));
    }
    for (pugi::xml_node a : node.children("answer")) {
      AVATARA_TRY(answer, readAnswer(a));
      intent.answers.push_back(std::move(answer));
    }
    if (intent.patterns.empty()) return xml_.error(node, "<intent id=\"" + intent.id + "\"> has no <pattern>");
    if (!intent.recipe.empty() && !set_.recipes.count(intent.recipe))
      return xml_.error(node, "recipe=\"" + intent.recipe + "\" names no <recipe> in this file");
    if (intent.recipe.empty() && intent.answers.empty())
      return xml_.error(node, "<intent id=\"" + intent.id + "\"> has neither an <answer> nor a recipe to start");
    set_.intents.push_back(std::move(intent));
    return success();
  }

  Status readRecipe(const pugi::xml_node& node) {
    AVATARA_CHECK(xml_.allowAttributes(node, {"id"}));
    AVATARA_CHECK(xml_.allowChildren(node, {"step"}));
    Recipe recipe;
    recipe.id = node.attribute("id").as_string();
    AVATARA_CHECK(unique(recipeIds_, node, recipe.id, "<recipe>"));
    recipe.line = xml_.lineOf(node);
    std::set<std::string> stepIds;
    for (pugi::xml_node s : node.children("step")) {
      AVATARA_CHECK(xml_.allowAttributes(s, {"id"}));
      AVATARA_CHECK(xml_.allowChildren(s, {"say", "on", "retry"}));
      Step step;
      step.id = s.attribute("id").as_string();
      AVATARA_CHECK(unique(stepIds, s, step.id, "<step>"));
      step.line = xml_.lineOf(s);
      for (pugi::xml_node say : s.children("say")) {
        AVATARA_TRY(prompt, readAnswer(say));
        step.prompts.push_back(std::move(prompt));
      }
      if (step.prompts.empty()) return xml_.error(s, "<step id=\"" + step.id + "\"> has no <say>");
      for (pugi::xml_node on : s.children("on")) {
        AVATARA_CHECK(xml_.allowAttributes(on, {"intent", "slot", "next"}));
        Expectation e;
        e.intent = on.attribute("intent").as_string();
        e.slot = on.attribute("slot").as_string();
        e.next = on.attribute("next").as_string();
        e.line = xml_.lineOf(on);
        if (e.intent.empty() == e.slot.empty()) return xml_.error(on, "<on> takes exactly one of intent= and slot=");
        if (!e.slot.empty() && !set_.slotTypes.count(e.slot)) return xml_.error(on, "slot=\"" + e.slot + "\" names no <slot>");
        if (!trimmed(on.text().get()).empty() || on.first_child().type() == pugi::node_element) {
          AVATARA_TRY(markup, readMarkup(on));
          e.markup = std::move(markup);
        }
        step.expectations.push_back(std::move(e));
      }
      for (pugi::xml_node r : s.children("retry")) {
        AVATARA_CHECK(xml_.allowAttributes(r, {}));
        AVATARA_TRY(markup, readMarkup(r));
        step.retries.push_back(std::move(markup));
      }
      recipe.steps.push_back(std::move(step));
    }
    if (recipe.steps.empty()) return xml_.error(node, "<recipe id=\"" + recipe.id + "\"> has no <step>");
    // Every `next` goes to a step of this recipe.
    pugi::xml_node s = node.child("step");
    for (const Step& step : recipe.steps) {
      pugi::xml_node on = s.child("on");
      for (const Expectation& e : step.expectations) {
        if (!e.next.empty() && !recipe.step(e.next))
          return xml_.error(on, "next=\"" + e.next + "\" names no <step> of <recipe id=\"" + recipe.id + "\">");
        on = on.next_sibling("on");
      }
      s = s.next_sibling("step");
    }
    set_.recipes[recipe.id] = std::move(recipe);
    return success();
  }

  // Expectations name intents, which are read after recipes.
  Status checkReferences(const pugi::xml_node& root) {
    for (pugi::xml_node r : root.children("recipe"))
      for (pugi::xml_node s : r.children("step"))
        for (pugi::xml_node on : s.children("on")) {
          const std::string intent = on.attribute("intent").as_string();
          if (!intent.empty() && !set_.intent(intent)) return xml_.error(on, "intent=\"" + intent + "\" names no <intent> in this file");
        }
    if (!set_.moments.answers.count("fallback"))
      return xml_.error(root, "has no <moment id=\"fallback\">: what the avatar says when it understood nothing");
    return success();
  }

  const XmlFile& xml_;
  RecipeSet set_;
  std::set<std::string> synonymIds_, slotIds_, intentIds_, recipeIds_, momentIds_;
};

}  // namespace

std::vector<std::string> domainSentences(const RecipeSet& recipes, std::size_t perPattern) {
  // Written words, lower case, as a recogniser's dictionary spells them.
  const auto spoken = [](const std::string& text) {
    std::string out;
    for (char c : text) {
      const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '\'' || (c & 0x80);
      out += keep ? char(std::tolower(static_cast<unsigned char>(c))) : ' ';
    }
    return std::string(trimmed(out));
  };
  std::vector<std::string> sentences;
  const auto slotPhrases = [&](const std::string& slot) {
    std::vector<std::string> phrases;
    for (const SlotValue& v : recipes.slotTypes.at(slot).values)
      for (const std::string& w : v.written) phrases.push_back(w);
    return phrases;
  };
  for (const Intent& intent : recipes.intents)
    for (const Pattern& pattern : intent.patterns) {
      std::size_t variants = 1;
      for (const Term& t : pattern.terms) {
        const std::size_t n = t.slot.empty() ? t.written.size() : slotPhrases(t.slot).size();
        variants = std::max(variants, std::max<std::size_t>(n, t.optional ? 2 : 1));
      }
      variants = std::min(variants, perPattern);
      for (std::size_t k = 0; k < variants; ++k) {
        std::string sentence;
        for (const Term& t : pattern.terms) {
          if (t.optional && k % 2 == 1) continue;
          const std::vector<std::string> choices = t.slot.empty() ? t.written : slotPhrases(t.slot);
          if (choices.empty()) continue;  // a number slot: digits, spoken separately
          sentence += " " + choices[k % choices.size()];
        }
        if (!spoken(sentence).empty()) sentences.push_back(spoken(sentence));
      }
    }
  for (const auto& [id, written] : recipes.synonymsWritten)
    for (const std::string& w : written) sentences.push_back(spoken(w));
  for (const auto& [id, slot] : recipes.slotTypes)
    for (const SlotValue& v : slot.values)
      for (const std::string& w : v.written) sentences.push_back(spoken(w));
  return sentences;
}

Result<RecipeSet> loadRecipeSet(const std::filesystem::path& file) {
  AVATARA_TRY(xml, XmlFile::load(file));
  return Reader(xml).read();
}

Result<RecipeBook> loadRecipeBook(const std::filesystem::path& folderOrFile) {
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(folderOrFile, ec)) {
    for (const auto& entry : std::filesystem::directory_iterator(folderOrFile, ec))
      if (entry.path().extension() == ".xml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) return errorAt(folderOrFile.string(), "holds no recipe files (*.xml)");
  } else if (std::filesystem::exists(folderOrFile, ec)) {
    files.push_back(folderOrFile);
  } else {
    return errorAt(folderOrFile.string(), "no such file or folder");
  }
  RecipeBook book;
  for (const auto& f : files) {
    AVATARA_TRY(set, loadRecipeSet(f));
    const std::string language = set.language;
    if (book.languages.count(language))
      return errorAt(f.string(), "a second recipe file for lang=\"" + language + "\" (the first is " +
                                     book.languages.at(language).file.string() + ")");
    book.languages.emplace(language, std::move(set));
  }
  return book;
}

}  // namespace avatara::dialogue
