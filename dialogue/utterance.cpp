#include "dialogue/utterance.h"

#include <array>

#include "runtime/core/utf8.h"

namespace avatara::dialogue {

namespace {

// Full-width forms (Ａ, ５) as their ASCII letters and digits: Chinese input methods type them.
char32_t folded(char32_t c) {
  if (c >= 0xFF01 && c <= 0xFF5E) return c - 0xFEE0;
  return c;
}

bool isLatinLetter(char32_t c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= 0xC0 && c <= 0x24F && c != 0xD7 && c != 0xF7); }
bool isDigit(char32_t c) { return c >= '0' && c <= '9'; }

// Plural and possessive endings, the only inflection worth undoing for matching a help desk's
// questions: "books", "libraries", "classes" → "book", "library", "class". Words of three
// letters or fewer ("bus", "yes", "is") are kept as they are.
std::string englishStem(std::string w) {
  if (w.size() <= 3) return w;
  const auto ends = [&](std::string_view tail) { return w.size() > tail.size() && w.compare(w.size() - tail.size(), tail.size(), tail) == 0; };
  if (ends("ies") && w.size() > 4) return w.substr(0, w.size() - 3) + "y";
  if (ends("sses") || ends("xes") || ends("ches") || ends("shes")) return w.substr(0, w.size() - 2);
  if (ends("ss") || ends("us") || ends("is")) return w;
  if (ends("s")) return w.substr(0, w.size() - 1);
  return w;
}

}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& language) {
  std::vector<Token> tokens;
  std::string word;
  bool digits = false;
  const auto flush = [&] {
    if (word.empty()) return;
    Token t;
    t.number = digits;
    t.text = digits || language != "en" ? word : englishStem(word);
    tokens.push_back(std::move(t));
    word.clear();
  };
  for (std::size_t i = 0; i < text.size();) {
    const utf8::CodePoint cp = utf8::decode(text, i);
    i += cp.length;
    const char32_t c = folded(cp.value);
    if (c == '\'' || c == 0x2019) continue;  // "what's" is one word
    if (isDigit(c)) {
      if (!digits) flush();
      digits = true;
      word += char(c);
    } else if (isLatinLetter(c)) {
      if (digits) flush();
      digits = false;
      word += c < 0x80 ? std::string(1, char(c >= 'A' && c <= 'Z' ? c + 32 : c)) : utf8::encode(c);
    } else {
      flush();
      digits = false;
      if (utf8::isHan(c)) tokens.push_back({utf8::encode(c), false, true});
    }
  }
  flush();
  return tokens;
}

std::vector<std::string> tokenTexts(std::string_view text, const std::string& language) {
  std::vector<std::string> out;
  for (Token& t : tokenize(text, language)) out.push_back(std::move(t.text));
  return out;
}

std::vector<Token> spokenDigitsAsNumbers(std::vector<Token> tokens) {
  static const std::array<const char*, 10> english{"zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"};
  static const std::array<const char*, 10> chinese{"零", "一", "二", "三", "四", "五", "六", "七", "八", "九"};
  const auto digitOf = [&](const Token& t) -> int {
    if (t.text == "oh") return 0;
    if (t.text == "两") return 2;
    for (int d = 0; d < 10; ++d)
      if (t.text == english[std::size_t(d)] || t.text == chinese[std::size_t(d)]) return d;
    return -1;
  };
  std::vector<Token> out;
  // A run of spoken digits (and written ones) becomes one number; a lone "one" stays a word
  // ("one book") unless it joins others.
  for (std::size_t i = 0; i < tokens.size();) {
    std::size_t j = i;
    std::string number;
    while (j < tokens.size() && (tokens[j].number || digitOf(tokens[j]) >= 0)) {
      number += tokens[j].number ? tokens[j].text : std::to_string(digitOf(tokens[j]));
      ++j;
    }
    if (j - i >= 2 || (j - i == 1 && tokens[i].number)) {
      out.push_back({number, true, false});
      i = j;
    } else {
      out.push_back(std::move(tokens[i]));
      ++i;
    }
  }
  return out;
}

}  // namespace avatara::dialogue
