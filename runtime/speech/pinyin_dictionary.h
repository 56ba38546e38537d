// Reading Chinese characters as tone-numbered pinyin, which is what espeak-ng's Mandarin voice
// (cmn-latn-pinyin) pronounces correctly. The readings come from a Rime dictionary (Debian's
// rime-data-terra-pinyin: terra_pinyin.dict.yaml, "text<TAB>pinyin<TAB>weight" per line, single
// characters and phrases). Text is read by longest phrase match, so 爸爸 is "ba4 ba5" and a
// character with several readings takes the one its phrase gives, else its most frequent one.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>

#include "runtime/core/result.h"

namespace avatara::speech {

class PinyinDictionary {
 public:
  static Result<PinyinDictionary> load(const std::filesystem::path& file);

  // True when the text holds a CJK ideograph.
  static bool hasHan(std::string_view utf8);
  // Han characters become space-separated syllables ("爸爸妈妈" → "ba4 ba5 ma1 ma5"); Chinese
  // punctuation becomes its ASCII counterpart; everything else is kept. A character the
  // dictionary lacks is dropped, and counted in `unknown`.
  std::string toPinyin(std::string_view utf8, std::size_t* unknown = nullptr) const;

  std::size_t size() const { return readings_.size(); }

 private:
  struct Reading {
    std::string pinyin;
    double weight = 0;
  };
  std::unordered_map<std::string, Reading> readings_;  // text (UTF-8) → its most likely reading
  std::size_t longest_ = 1;                            // characters in the longest phrase
};

}  // namespace avatara::speech
