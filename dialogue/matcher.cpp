#include "dialogue/matcher.h"

#include <algorithm>

namespace avatara::dialogue {

bool phraseAt(const std::vector<Token>& tokens, std::size_t at, const Phrase& phrase) {
  if (phrase.empty() || at + phrase.size() > tokens.size()) return false;
  for (std::size_t k = 0; k < phrase.size(); ++k)
    if (tokens[at + k].text != phrase[k]) return false;
  return true;
}

namespace {

// The slot's value at `at`, the longest phrase there: its length in tokens, 0 if none.
std::size_t slotAt(const Slot& slot, const std::vector<Token>& tokens, std::size_t at, SlotFill& fill, const std::string& language) {
  if (slot.kind == Slot::Kind::Number) {
    const Token& t = tokens[at];
    const int digits = int(t.text.size());
    if (!t.number || digits < slot.minDigits || digits > slot.maxDigits) return 0;
    fill.value = t.text;
    if (slot.sayDigits) {
      // Digit by digit: spaced in English ("2 9 3 8"), as characters in Chinese (二九三八),
      // which the Mandarin voice reads one by one.
      static const char* const han[] = {"零", "一", "二", "三", "四", "五", "六", "七", "八", "九"};
      fill.said.clear();
      for (char c : t.text) {
        if (language == "zh") fill.said += han[c - '0'];
        else fill.said += fill.said.empty() ? std::string(1, c) : std::string(" ") + c;
      }
    } else {
      fill.said = t.text;
    }
    fill.first = fill.last = at;
    return 1;
  }
  std::size_t best = 0;
  for (const SlotValue& v : slot.values)
    for (const Phrase& p : v.phrases)
      if (p.size() > best && phraseAt(tokens, at, p)) {
        best = p.size();
        fill.value = v.id;
        fill.said = v.say;
        fill.first = at;
        fill.last = at + p.size() - 1;
      }
  return best;
}

struct PatternResult {
  bool complete = false;
  std::size_t meaningfulMatched = 0;  // meaningful tokens the matched terms took
  std::size_t requiredTerms = 0, requiredMatched = 0;
  std::vector<bool> used;  // tokens the pattern took
  std::size_t patternTokens = 0;
  std::size_t lastToken = 0;
};

// The placement of the pattern's terms, in order, that accounts for the most meaningful tokens
// (then the most tokens, then the latest end): a small dynamic programme over (term, position),
// since the earliest place for each term is not always the best ("在哪里": 哪里 rather than 在哪).
PatternResult tryPattern(const RecipeSet& recipes, const Pattern& pattern, const std::vector<Token>& tokens,
                         const std::vector<bool>& meaningful) {
  const std::size_t n = tokens.size(), terms = pattern.terms.size();
  // What each term can take where: its longest phrase (or slot value) starting there.
  std::vector<std::vector<std::size_t>> length(terms, std::vector<std::size_t>(n, 0));
  for (std::size_t t = 0; t < terms; ++t) {
    const Term& term = pattern.terms[t];
    for (std::size_t at = 0; at < n; ++at) {
      if (!term.slot.empty()) {
        SlotFill fill;
        length[t][at] = slotAt(recipes.slotTypes.at(term.slot), tokens, at, fill, recipes.language);
      } else {
        for (const Phrase& p : term.alternatives)
          if (p.size() > length[t][at] && phraseAt(tokens, at, p)) length[t][at] = p.size();
      }
    }
  }
  struct Best {
    bool possible = false;
    std::size_t required = 0, covered = 0, taken = 0, last = 0;
    std::size_t choice = SIZE_MAX;  // the position taken, SIZE_MAX: the term skipped
    bool better(const Best& o) const {
      if (possible != o.possible) return possible;
      if (required != o.required) return required > o.required;
      if (covered != o.covered) return covered > o.covered;
      if (taken != o.taken) return taken > o.taken;
      return last > o.last;
    }
  };
  // best[t][c]: terms t.. placed at or after token c.
  std::vector<std::vector<Best>> best(terms + 1, std::vector<Best>(n + 1));
  for (std::size_t c = 0; c <= n; ++c) best[terms][c].possible = true;
  for (std::size_t t = terms; t-- > 0;) {
    const Term& term = pattern.terms[t];
    for (std::size_t c = n + 1; c-- > 0;) {
      Best b;
      // Skipped: allowed for an optional term; a required one counts as missing (kept only to
      // measure a near miss).
      const Best& rest = best[t + 1][c];
      if (rest.possible) {
        b = rest;
        b.choice = SIZE_MAX;
        if (!term.optional) b.possible = false;
      }
      for (std::size_t at = c; at < n; ++at) {
        const std::size_t len = length[t][at];
        if (!len) continue;
        const Best& after = best[t + 1][at + len];
        Best candidate = after;
        candidate.required += !term.optional;
        for (std::size_t k = at; k < at + len; ++k) candidate.covered += meaningful[k];
        candidate.taken += len;
        candidate.last = std::max(after.taken ? after.last : 0, at + len - 1);
        candidate.choice = at;
        if (candidate.better(b)) b = candidate;
      }
      best[t][c] = b;
    }
  }
  PatternResult r;
  r.used.assign(n, false);
  for (const Term& term : pattern.terms) r.requiredTerms += !term.optional;
  std::size_t c = 0;
  for (std::size_t t = 0; t < terms; ++t) {
    const Best& b = best[t][c];
    if (b.choice == SIZE_MAX) continue;
    const std::size_t len = length[t][b.choice];
    for (std::size_t k = b.choice; k < b.choice + len; ++k) {
      r.used[k] = true;
      r.meaningfulMatched += meaningful[k];
    }
    r.patternTokens += len;
    r.lastToken = b.choice + len - 1;
    r.requiredMatched += !pattern.terms[t].optional;
    c = b.choice + len;
  }
  r.complete = r.requiredMatched == r.requiredTerms;
  return r;
}

// The slots an intent's patterns or answers name: their tokens count toward its coverage.
bool usesSlot(const Intent& intent, const std::string& slot) {
  for (const Pattern& p : intent.patterns)
    for (const Term& t : p.terms)
      if (t.slot == slot) return true;
  for (const Answer& a : intent.answers)
    if (a.conditionSlot == slot || a.markup.find("{" + slot + "}") != std::string::npos) return true;
  return false;
}

}  // namespace

const Match* Understanding::of(const std::string& intent) const {
  for (const Match& m : matches)
    if (m.intent->id == intent) return &m;
  return nullptr;
}

Understanding understand(const RecipeSet& recipes, std::string_view utterance) {
  Understanding u;
  u.tokens = spokenDigitsAsNumbers(tokenize(utterance, recipes.language));
  // A question, not an essay: what lies beyond is not read (kMaxTokens).
  if (u.tokens.size() > kMaxTokens) u.tokens.resize(kMaxTokens);
  const std::vector<Token>& tokens = u.tokens;
  std::vector<bool> meaningful(tokens.size());
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    meaningful[i] = !recipes.isStopword(tokens[i].text);
    u.meaningful += meaningful[i];
  }
  // Slots anywhere in the utterance, longest value first, each token taken once.
  std::vector<bool> taken(tokens.size(), false);
  for (const auto& [id, slot] : recipes.slotTypes)
    for (std::size_t at = 0; at < tokens.size(); ++at) {
      if (taken[at] || u.filled.count(id)) continue;
      SlotFill fill;
      if (slotAt(slot, tokens, at, fill, recipes.language) == 0) continue;
      u.filled[id] = fill;
      for (std::size_t k = fill.first; k <= fill.last; ++k) taken[k] = true;
    }

  double nearMissShare = 0.0;
  for (const Intent& intent : recipes.intents) {
    Match best;
    for (const Pattern& pattern : intent.patterns) {
      PatternResult r = tryPattern(recipes, pattern, tokens, meaningful);
      if (!r.complete) {
        // Close: most of a pattern of two terms or more, and something meaningful among what
        // matched ("can you" alone is close to nothing).
        if (r.requiredTerms >= 2 && r.requiredMatched * 2 >= r.requiredTerms && r.meaningfulMatched > 0) {
          const double share = double(r.requiredMatched) / double(r.requiredTerms);
          if (share > nearMissShare) {
            nearMissShare = share;
            u.nearMiss = {&intent, share, r.patternTokens, r.lastToken};
          }
        }
        continue;
      }
      for (const auto& [id, fill] : u.filled)
        if (usesSlot(intent, id))
          for (std::size_t k = fill.first; k <= fill.last; ++k) r.used[k] = true;
      std::size_t covered = 0;
      for (std::size_t i = 0; i < tokens.size(); ++i) covered += r.used[i] && meaningful[i];
      const double coverage = u.meaningful ? double(covered) / double(u.meaningful) : (r.patternTokens ? 1.0 : 0.0);
      if (!best.intent || coverage > best.coverage || (coverage == best.coverage && r.patternTokens > best.patternTokens))
        best = {&intent, coverage, r.patternTokens, r.lastToken};
    }
    if (best.intent) u.matches.push_back(best);
  }
  // Best first; equal ones keep the order they were written in.
  std::stable_sort(u.matches.begin(), u.matches.end(), [](const Match& a, const Match& b) {
    if (a.coverage != b.coverage) return a.coverage > b.coverage;
    if (a.patternTokens != b.patternTokens) return a.patternTokens > b.patternTokens;
    return a.lastToken > b.lastToken;
  });
  if (!u.matches.empty()) u.nearMiss = {};
  return u;
}

}  // namespace avatara::dialogue
