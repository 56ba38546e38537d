#include "dialogue/conversation.h"

#include "runtime/core/xml_text.h"

namespace avatara::dialogue {

namespace {

// A match that means something: it accounts for some of the utterance's meaningful words (or
// the utterance has none, as "yes" might not in a language that lists it as a stopword).
bool meaningful(const Match* m, const Understanding& u) { return m && (m->coverage > 0.0 || u.meaningful == 0); }

// The text of script markup: tags dropped, entities decoded, sentences joined.
std::string plainText(const std::string& markup, const std::string& language) {
  std::string out;
  bool inTag = false;
  for (std::size_t i = 0; i < markup.size(); ++i) {
    const char c = markup[i];
    if (c == '<') {
      inTag = true;
      if (markup.compare(i, 11, "</sentence>") == 0 && language != "zh") out += ' ';
      continue;
    }
    if (c == '>') {
      inTag = false;
      continue;
    }
    if (inTag) continue;
    if (c == '&') {
      static const std::pair<const char*, char> entities[] = {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
      bool decoded = false;
      for (const auto& [name, ch] : entities)
        if (markup.compare(i, std::char_traits<char>::length(name), name) == 0) {
          out += ch;
          i += std::char_traits<char>::length(name) - 1;
          decoded = true;
          break;
        }
      if (decoded) continue;
    }
    out += c;
  }
  // One space between words, none at the ends.
  std::string tidy;
  for (char c : out) {
    const bool space = c == ' ' || c == '\n' || c == '\t';
    if (space && (tidy.empty() || tidy.back() == ' ')) continue;
    tidy += space ? ' ' : c;
  }
  while (!tidy.empty() && tidy.back() == ' ') tidy.pop_back();
  return tidy;
}

}  // namespace

Conversation::Conversation(const RecipeBook& book, const std::string& language) : book_(book) {
  if (!setLanguage(language) && !book.languages.empty()) recipes_ = &book.languages.begin()->second;
}

bool Conversation::setLanguage(const std::string& language) {
  const RecipeSet* set = book_.language(language);
  if (!set) return false;
  recipes_ = set;
  clearContext();
  rotation_.clear();
  return true;
}

void Conversation::clearContext() {
  lastIntent_ = nullptr;
  lastSlots_.clear();
  recipe_ = nullptr;
  step_ = nullptr;
  retries_ = 0;
  recipeSlots_.clear();
  clarifying_ = nullptr;
  clarifyingSlots_.clear();
}

std::string Conversation::choose(const std::vector<Answer>& answers, const Slots& values) {
  const auto holds = [&](const Answer& a) {
    if (a.conditionSlot.empty()) return true;
    const auto given = values.find(a.conditionSlot);
    return given != values.end() && (a.conditionValue.empty() || given->second.value == a.conditionValue);
  };
  const Answer* first = nullptr;
  std::vector<const Answer*> equal;
  for (const Answer& a : answers) {
    if (!holds(a)) continue;
    if (!first) first = &a;
    if (a.conditionSlot == first->conditionSlot && a.conditionValue == first->conditionValue) equal.push_back(&a);
  }
  if (!first) return {};
  // Keyed by where the answers were written: the same list asked again says its next one.
  std::size_t& turn = rotation_[std::to_string(first->line) + "@" + std::to_string(reinterpret_cast<std::uintptr_t>(&answers))];
  return equal[turn++ % equal.size()]->markup;
}

Turn Conversation::say(const std::string& intent, const std::vector<std::string>& markups, const Slots& values, const std::string& title) {
  Turn turn;
  turn.intent = intent;
  turn.language = recipes_->language;
  std::string body;
  for (const std::string& m : markups) body += m;
  // {slot} becomes how the answer says its value; {title} the intent a clarification guesses.
  std::string markup;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const std::size_t close = body[i] == '{' ? body.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      markup += body[i];
      continue;
    }
    const std::string name = body.substr(i + 1, close - i - 1);
    if (name == "title") markup += xml_text::escape(title);
    else if (const auto s = values.find(name); s != values.end()) markup += xml_text::escape(s->second.said);
    i = close;
  }
  turn.script = "<script version=\"1\" lang=\"" + turn.language + "\">" + markup + "</script>";
  turn.text = plainText(markup, turn.language);
  for (const auto& [id, fill] : values) turn.filled[id] = fill.value;
  if (recipe_) {
    turn.recipe = recipe_->id;
    turn.step = step_->id;
  }
  return turn;
}

Turn Conversation::moment(const std::string& id, const std::string& title) {
  const auto found = recipes_->moments.answers.find(id);
  if (found == recipes_->moments.answers.end()) return say(id, {}, {});
  return say(id, {choose(found->second, {})}, {}, title);
}

Turn Conversation::answer(const Intent& intent, const Slots& values) {
  if (!intent.recipe.empty()) {
    const Recipe& recipe = recipes_->recipes.at(intent.recipe);
    return enter(recipe, recipe.steps.front(), values, {});
  }
  lastIntent_ = &intent;
  lastSlots_ = values;
  Turn turn = say(intent.id, {choose(intent.answers, values)}, values);
  turn.ends = intent.closes;
  return turn;
}

// Enters a step and says its prompt; a step whose slot the visitor has given already ("renew my
// books, card 2938 4410") is passed through at once, as a clerk would not ask again.
Turn Conversation::enter(const Recipe& recipe, const Step& step, Slots values, std::vector<std::string> before) {
  const Step* at = &step;
  for (std::size_t hops = 0; hops <= recipe.steps.size(); ++hops) {
    before.push_back(choose(at->prompts, values));
    const Expectation* given = nullptr;
    for (const Expectation& e : at->expectations)
      if (!e.slot.empty() && values.count(e.slot)) {
        given = &e;
        break;
      }
    if (!given || hops == recipe.steps.size()) break;
    // The prompt asked for what is given: say what follows instead.
    before.pop_back();
    if (!given->markup.empty()) before.push_back(given->markup);
    if (given->next.empty()) {
      at = nullptr;
      break;
    }
    at = recipe.step(given->next);
  }
  const bool ongoing = at && !at->expectations.empty();
  recipe_ = ongoing ? &recipe : nullptr;
  step_ = ongoing ? at : nullptr;
  retries_ = 0;
  recipeSlots_ = ongoing ? values : Slots{};
  Turn turn = say(recipe.id + "/" + (at ? at->id : "end"), before, values);
  if (!ongoing) lastIntent_ = nullptr;
  return turn;
}

Turn Conversation::inRecipe(const Understanding& u) {
  const Recipe& recipe = *recipe_;
  const Step& step = *step_;
  Slots filled = recipeSlots_;
  for (const auto& [id, fill] : u.filled) filled[id] = fill;
  for (const Expectation& e : step.expectations) {
    const bool met = e.slot.empty() ? meaningful(u.of(e.intent), u) : u.filled.count(e.slot) > 0;
    if (!met) continue;
    std::vector<std::string> before;
    if (!e.markup.empty()) before.push_back(e.markup);
    if (e.next.empty()) {
      recipe_ = nullptr;
      step_ = nullptr;
      recipeSlots_.clear();
      return say(recipe.id + "/end", before, filled);
    }
    return enter(recipe, *recipe.step(e.next), filled, std::move(before));
  }
  // Not an answer to the step: a new subject breaks away from the recipe...
  const Match* other = u.best();
  if (other && other->coverage >= 1.0 / 3.0) {
    recipe_ = nullptr;
    step_ = nullptr;
    recipeSlots_.clear();
    return answer(*other->intent, u.filled);
  }
  // ...anything else is asked again, then let go.
  const std::size_t allowed = step.retries.empty() ? 1 : step.retries.size();
  if (retries_ < allowed) {
    const std::string again = step.retries.empty() ? choose(step.prompts, filled) : step.retries[retries_];
    ++retries_;
    return say(recipe.id + "/" + step.id, {again}, filled);
  }
  recipe_ = nullptr;
  step_ = nullptr;
  recipeSlots_.clear();
  return moment("abandon");
}

Turn Conversation::arrive() {
  clearContext();
  return moment("arrive");
}

Turn Conversation::leave() {
  clearContext();
  Turn turn = moment("leave");
  turn.ends = true;
  return turn;
}

Turn Conversation::respond(std::string_view utterance) {
  const Understanding u = understand(*recipes_, utterance);
  // The answer to "did you mean…?".
  if (clarifying_) {
    const Intent* guessed = clarifying_;
    const Slots guessedSlots = clarifyingSlots_;
    clarifying_ = nullptr;
    clarifyingSlots_.clear();
    const Match* yes = u.of("yes");
    const Match* best = u.best();
    if (meaningful(yes, u) && best && best->intent->id == "yes") return answer(*guessed, guessedSlots);
  }
  if (recipe_) return inRecipe(u);

  const Match* best = u.best();
  if (meaningful(best, u)) {
    Slots filled = u.filled;
    return answer(*best->intent, filled);
  }
  // A slot alone continues the last topic: "and on Sunday?" after the opening hours.
  if (lastIntent_ && lastIntent_->followUp && !u.filled.empty()) {
    Slots merged = lastSlots_;
    bool relevant = false;
    for (const auto& [id, fill] : u.filled) {
      for (const Answer& a : lastIntent_->answers)
        relevant = relevant || a.conditionSlot == id || a.markup.find("{" + id + "}") != std::string::npos;
      merged[id] = fill;
    }
    if (relevant) return answer(*lastIntent_, merged);
  }
  if (u.nearMiss.intent && recipes_->moments.answers.count("clarify")) {
    clarifying_ = u.nearMiss.intent;
    clarifyingSlots_ = u.filled;
    return moment("clarify", u.nearMiss.intent->title);
  }
  return moment("fallback");
}

}  // namespace avatara::dialogue
