// One visitor's conversation with the desk: the dialogue state the recipes drive. Each turn
// understands the visitor (matcher.h) against the context — the recipe step waiting for an
// answer, the last topic and its slots, a "did you mean...?" asked — and answers with a script
// in Avatara's format that the pipeline turns into speech, face and gestures. The conversation
// follows the habits of one: a greeting on arrival, an answer or a recipe for a need, a
// clarification when it is unsure, asking back when it understood nothing, leaving a recipe
// when the visitor changes the subject, a goodbye on leaving.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "dialogue/matcher.h"
#include "dialogue/recipes.h"

namespace avatara::dialogue {

struct Turn {
  std::string intent;    // the intent answered, "recipe/step", or a moment ("fallback", "arrive")
  std::string language;  // of the script
  std::string script;    // <script version="1" lang="…"> with the answer's sentences
  std::string text;      // the words alone, for the transcript
  std::map<std::string, std::string> filled;  // the values this turn used (slot → value id or digits)
  std::string recipe, step;  // where a recipe stands after the turn; empty when none is going on
  bool ends = false;     // the conversation is over
};

class Conversation {
 public:
  // `book` must outlive the conversation. An unknown language is taken as the book's first.
  Conversation(const RecipeBook& book, const std::string& language);

  Turn arrive();
  Turn respond(std::string_view utterance);
  Turn leave();

  // Switches the language; the context (recipe, topic) starts afresh. False when the book has
  // no recipes in it.
  bool setLanguage(const std::string& language);
  const std::string& language() const { return recipes_->language; }
  const RecipeSet& recipes() const { return *recipes_; }

 private:
  using Slots = std::map<std::string, SlotFill>;
  Turn say(const std::string& intent, const std::vector<std::string>& markups, const Slots& values, const std::string& title = {});
  std::string choose(const std::vector<Answer>& answers, const Slots& values);
  Turn answer(const Intent& intent, const Slots& values);
  Turn enter(const Recipe& recipe, const Step& step, Slots values, std::vector<std::string> before);
  Turn inRecipe(const Understanding& u);
  Turn moment(const std::string& id, const std::string& title = {});
  void clearContext();

  const RecipeBook& book_;
  const RecipeSet* recipes_ = nullptr;
  // The context.
  const Intent* lastIntent_ = nullptr;
  Slots lastSlots_;
  const Recipe* recipe_ = nullptr;
  const Step* step_ = nullptr;
  std::size_t retries_ = 0;
  Slots recipeSlots_;
  const Intent* clarifying_ = nullptr;
  Slots clarifyingSlots_;
  std::map<std::string, std::size_t> rotation_;  // answers of equal condition take turns
};

}  // namespace avatara::dialogue
