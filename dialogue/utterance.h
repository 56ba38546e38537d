// Visitors' words and recipes' patterns cut into the same tokens, so that matching compares like
// with like: Latin words lower-cased and, in English, reduced to a crude stem ("books" → "book",
// "libraries" → "library", "what's" → "whats"); each Chinese character a token of its own (a
// recipe's 开门 is two tokens that must stand together); digits in runs; full-width letters and
// digits folded to ASCII; everything else a separator.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace avatara::dialogue {

struct Token {
  std::string text;       // normalised
  bool number = false;    // a run of digits
  bool han = false;       // a Chinese character
};

std::vector<Token> tokenize(std::string_view text, const std::string& language);

// Only the tokens' texts.
std::vector<std::string> tokenTexts(std::string_view text, const std::string& language);

// Spoken digits as digits: "one two three" → "1 2 3", 一二三 → 123 (recognised speech reads a
// card number in words; a number slot takes digits).
std::vector<Token> spokenDigitsAsNumbers(std::vector<Token> tokens);

}  // namespace avatara::dialogue
