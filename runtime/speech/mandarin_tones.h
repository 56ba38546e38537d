// The tones a Mandarin speaker says, not only the ones a dictionary lists for each character:
// the neutral tone of particles and reduplicated kinship words and verbs (吧 ba5, 妈妈 ma1 ma5,
// 看看 kan4 kan5), and the sandhi of 一 and 不 (一起 yi4 qi3, 一定 yi2 ding4, 第一 di4 yi1,
// 不是 bu2 shi4). Third-tone sandhi is left to the voice: espeak-ng's Mandarin changes a third
// tone before another itself, so spelling it out would change it twice.
#pragma once

#include <string>
#include <vector>

namespace avatara::speech {

struct ReadSyllable {
  std::string character;    // as written, one character
  std::string pinyin;       // tone-numbered, "yi1"
  bool fromPhrase = false;  // the dictionary read a whole phrase: its tones are already as spoken
  bool wordStart = false;
  bool wordEnd = false;
};

// The tone digit of a syllable (5 for the neutral tone, 0 when it has none).
int toneOf(const std::string& pinyin);
std::string withTone(const std::string& pinyin, int tone);
// Without tone digits: "jin1 tian1" → "jin tian".
std::string toneless(const std::string& pinyin);

// Applies the rules to one clause (a run of Chinese characters between punctuation).
void applyToneRules(std::vector<ReadSyllable>& clause);

}  // namespace avatara::speech
