// Which intent an utterance asks for, and the slots it fills. Every pattern is tried: its terms
// must appear in order (a visitor's other words may stand between them; a term's own tokens
// stand together), and the best pattern is the one that accounts for the largest share of the
// utterance's meaningful tokens (stopwords do not count), ties going to the longer pattern, then
// to the one matched later in the utterance (what is said last is what is asked: "thanks,
// goodbye" is a goodbye), then to the intent written first. An utterance no pattern fully matches may still come close
// — most terms of a longer pattern — which the conversation turns into "did you mean...?".
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dialogue/recipes.h"
#include "dialogue/utterance.h"

namespace avatara::dialogue {

struct SlotFill {
  std::string value;  // a list value's id, or a number's digits
  std::string said;   // how an answer says it
  std::size_t first = 0, last = 0;  // the tokens it took
};

struct Match {
  const Intent* intent = nullptr;
  double coverage = 0.0;  // share of the meaningful tokens the pattern and its slots account for
  std::size_t patternTokens = 0;
  std::size_t lastToken = 0;  // where its last term matched: of two equal matches, the later is meant

};

struct Understanding {
  std::vector<Token> tokens;
  std::map<std::string, SlotFill> filled;  // every slot the utterance fills, pattern or not
  std::vector<Match> matches;             // every intent fully matched, best first
  Match nearMiss;                         // the best partial match (intent null when none)
  std::size_t meaningful = 0;             // tokens that are not stopwords
  const Match* best() const { return matches.empty() ? nullptr : &matches.front(); }
  // The match of this intent, if it matched.
  const Match* of(const std::string& intent) const;
};

// Only the first kMaxTokens tokens of an utterance are read.
inline constexpr std::size_t kMaxTokens = 256;

Understanding understand(const RecipeSet& recipes, std::string_view utterance);

// The tokens of `phrase` at `at` in `tokens`?
bool phraseAt(const std::vector<Token>& tokens, std::size_t at, const Phrase& phrase);

}  // namespace avatara::dialogue
