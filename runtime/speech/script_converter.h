// Between the two ways of writing Chinese. Reading dictionaries are keyed by one script (Rime's
// Terra Pinyin by traditional characters) while people type the other, and a character-by-
// character table is not enough: 发 is 發 in 发现 but 髮 in 头发, and the tone differs (fa1, fa4).
// A converter works on phrases; the OpenCC plugin implements it.
#pragma once

#include <string>
#include <string_view>

namespace avatara::speech {

class ScriptConverter {
 public:
  virtual ~ScriptConverter() = default;
  // Both keep every character that has no counterpart, so the result has as many characters as
  // the input whenever the conversion is one to one (it nearly always is).
  virtual std::string toTraditional(std::string_view utf8) const = 0;
  virtual std::string toSimplified(std::string_view utf8) const = 0;
};

}  // namespace avatara::speech
