// Reading Chinese text as tone-numbered pinyin, which is what espeak-ng's Mandarin voice
// (cmn-latn-pinyin) pronounces, and as words, which is what behaviour rules match.
//
// Simplified and traditional text alike: the text is segmented into words by the word list's
// frequencies (the most probable split, as jieba does), each word's reading comes from the
// reading dictionary — a phrase entry when it has one, else character by character, a
// character with several readings taking the one the word list gives this word, else its most
// frequent one — and then the tones a speaker says replace the dictionary's where they differ
// (mandarin_tones.h). The reading dictionary is keyed by traditional characters (Rime Terra
// Pinyin), so simplified text is converted first, phrase by phrase (ScriptConverter).
// Numbers written in digits are read as a Mandarin speaker reads them (mandarin_numbers.h).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/speech/reading_files.h"
#include "runtime/speech/script_converter.h"

namespace avatara::speech {

struct ReadToken {
  enum class Kind { Word, Number, Punctuation, Other };
  Kind kind = Kind::Other;
  std::string text;        // as written
  std::string pinyin;      // a word's or number's syllables, space-separated; punctuation's ASCII form
  std::size_t offset = 0;  // in bytes, in the text read
};

struct UnreadCharacter {
  std::string character;
  std::size_t offset = 0;  // in bytes, in the text read
};

struct MandarinReading {
  std::vector<ReadToken> tokens;
  std::vector<UnreadCharacter> unread;  // characters no dictionary has a reading for (dropped)
  // The whole as the voice reads it: "jin1 tian1 tian1 qi4 hen3 hao3, ..."
  std::string pinyin() const;
};

class MandarinReader {
 public:
  // `scripts` may be null: then only characters written as the dictionary writes them are read.
  static Result<MandarinReader> load(const ReadingFiles& files, std::shared_ptr<const ScriptConverter> scripts);

  // True when the text holds a Chinese character.
  static bool hasHan(std::string_view utf8);

  MandarinReading read(std::string_view utf8) const;
  // The text as the Mandarin voice is given it: words' and numbers' syllables space-separated,
  // punctuation in its ASCII form, anything else left out.
  std::string pinyin(std::string_view utf8) const;

  std::size_t readingCount() const { return readings_.size(); }
  std::size_t wordCount() const { return words_.size(); }

 private:
  struct Reading {
    std::string pinyin;
    double weight = -1;  // percent; -1 when the dictionary gives none
  };
  struct WordReading {
    std::string pinyin;  // toneless syllables
    double frequency = 0;
  };
  void readHan(std::string_view original, std::size_t offset, MandarinReading& out) const;
  const std::vector<Reading>* readingsOf(const std::string& traditional, const std::string& simplified,
                                         const std::string& original) const;
  const WordReading* mostFrequent(const std::string& simplified) const;

  std::unordered_map<std::string, std::vector<Reading>> readings_;  // text as the dictionary writes it → readings, in its order
  std::unordered_map<std::string, std::vector<WordReading>> words_;  // simplified word → readings, most frequent first
  std::unordered_map<std::string, double> wordFrequency_;           // simplified word → all its readings' frequency
  double logTotal_ = 0;                                             // log of the word list's total frequency
  std::size_t longest_ = 1;                                         // characters in the longest entry
  std::shared_ptr<const ScriptConverter> scripts_;
};

}  // namespace avatara::speech
