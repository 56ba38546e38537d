// Discourse recipes (docs/dialogue.md): what a help desk's avatar understands and answers, for
// one language per file. Intents are recognised by patterns of words, synonym sets and slots;
// recipes are small state machines for the dialogue structures that recur (a renewal: the card?
// its number? done); every answer is Avatara script markup, so the author chooses the
// expressions and gestures along with the words. Read from XML with every reference checked at
// load time: a pattern naming an unknown synonym set, a step going to no step, an answer holding
// an element the pipeline does not know are errors naming the file and line.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/result.h"

namespace avatara::dialogue {

// A run of tokens that must appear together (utterance.h tokenises both sides the same way).
using Phrase = std::vector<std::string>;

struct SlotValue {
  std::string id;               // what conditions test ("sunday")
  std::string say;              // what answers say ("Sunday"); the id if not given
  std::vector<Phrase> phrases;  // how visitors say it
  std::vector<std::string> written;  // the same phrases as the file writes them
};

// A value the visitor gives: one of a list, or a number (a card's digits, a count).
struct Slot {
  std::string id;
  enum class Kind { List, Number } kind = Kind::List;
  std::vector<SlotValue> values;  // List
  int minDigits = 1, maxDigits = 18;  // Number: how many digits it has
  bool sayDigits = false;             // Number: answers read it digit by digit ("1 2 3 4")
};

// One term of a pattern: one of its phrases, or a slot's value, at the next place in order.
struct Term {
  std::vector<Phrase> alternatives;  // empty for a slot term
  std::vector<std::string> written;  // the alternatives as the file writes them (a recogniser's words)
  std::string slot;                  // the slot it takes, if a slot term
  bool optional = false;
};

struct Pattern {
  std::vector<Term> terms;
  std::string text;  // as written, for messages and `--json`
  int line = 0;
};

// An answer: script markup (the content of a <script>, sentences or inline text), chosen when
// its condition holds: `slot` is filled (and has value `value`, when given).
struct Answer {
  std::string markup;
  std::string conditionSlot, conditionValue;
  int line = 0;
};

struct Intent {
  std::string id;
  std::string title;   // how a clarification names it ("opening hours")
  std::string topic;   // follow-ups ("and on Sunday?") reuse the last topic's intent
  std::vector<Pattern> patterns;
  std::vector<Answer> answers;  // the first whose condition holds; equal conditions take turns
  std::string recipe;           // starts this recipe instead of answering
  bool followUp = true;         // may be asked again by a slot alone
  bool closes = false;          // answering it ends the conversation (a goodbye)
  int line = 0;
};

// What a step waits for, and where it goes then.
struct Expectation {
  std::string intent;  // an intent's patterns match, or
  std::string slot;    // the slot is filled
  std::string next;    // the step to go to; empty: the recipe ends
  std::string markup;  // said before the next step's prompt (may be empty)
  int line = 0;
};

struct Step {
  std::string id;
  std::vector<Answer> prompts;  // what the avatar says on entering it (chosen as answers are)
  std::vector<Expectation> expectations;  // none: the recipe ends after the prompt
  std::vector<std::string> retries;       // said when the input fits no expectation, in turn
  int line = 0;
};

struct Recipe {
  std::string id;
  std::vector<Step> steps;  // the first is where it starts
  int line = 0;
  const Step* step(const std::string& id) const;
};

// The conversation's own moments, each a list of answers: `arrive` (a visitor comes),
// `leave` (goes), `fallback` (nothing understood: ask back), `clarify` (did you mean {title}?),
// `abandon` (a recipe's step got no usable answer after its retries). A clarify answer names
// the intent it guesses as {title}.
struct Moments {
  std::map<std::string, std::vector<Answer>> answers;
};

struct RecipeSet {
  std::filesystem::path file;
  std::string language;  // "en", "zh"
  std::string name;      // the desk's name
  std::vector<std::string> stopwords;  // tokens that carry no meaning for coverage
  std::map<std::string, std::vector<Phrase>> synonyms;
  std::map<std::string, std::vector<std::string>> synonymsWritten;  // as the file writes them
  std::map<std::string, Slot> slotTypes;
  std::vector<Intent> intents;
  std::map<std::string, Recipe> recipes;
  Moments moments;

  const Intent* intent(const std::string& id) const;
  bool isStopword(const std::string& token) const;
};

// One desk in several languages.
struct RecipeBook {
  std::map<std::string, RecipeSet> languages;
  const RecipeSet* language(const std::string& code) const;
};

// Reads one recipe file.
Result<RecipeSet> loadRecipeSet(const std::filesystem::path& file);
// A folder of recipe files (one per language, `*.xml`) or a single file.
Result<RecipeBook> loadRecipeBook(const std::filesystem::path& folderOrFile);

// What visitors may say to the desk, as sentences of written words: every pattern with each of
// its alternatives and slot values in turn (optional terms with and without), every synonym and
// slot value alone. What a recogniser's language model is estimated from.
std::vector<std::string> domainSentences(const RecipeSet& recipes, std::size_t perPattern = 24);

// The elements an answer may hold: the script format's sentence-level markup.
bool isScriptElement(std::string_view name);

}  // namespace avatara::dialogue
