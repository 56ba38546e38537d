#include "runtime/speech/mandarin_tones.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace avatara::speech {

namespace {

bool isOneOf(const std::string& c, std::initializer_list<std::string_view> set) {
  return std::find(set.begin(), set.end(), c) != set.end();
}

// Sentence and aspect particles, said in the neutral tone when they stand as words.
bool isParticle(const std::string& c) {
  return isOneOf(c, {"吧", "吗", "嗎", "呢", "啊", "呀", "嘛", "啦", "们", "們", "的", "了", "着", "著", "么", "麼", "哦", "喔"});
}

// Kinship words and monosyllabic verbs whose doubled form takes the neutral tone on its second
// half (妈妈, 看看); other doublings keep both tones (常常, 天天, 慢慢).
bool reduplicatesNeutral(const std::string& c) {
  return isOneOf(c, {"妈", "媽", "爸", "哥", "姐", "弟", "妹", "爷", "爺", "奶", "叔", "婶", "嬸", "舅", "姑", "姥", "宝", "寶",
                     "娃", "看", "想", "试", "試", "听", "聽", "说", "說", "走", "坐", "问", "問", "找", "尝", "嚐",
                     "聊", "玩", "谈", "談", "读", "讀", "写", "寫", "学", "學", "讲", "講", "摸", "笑", "动", "動", "歇",
                     "转", "轉", "逛", "查", "练", "練", "洗", "擦", "敲", "拍", "跳", "揉", "猜"});
}

// Digits, as opposed to the units 百, 千, 万 and 亿 before which 一 changes like any other
// (一百 yi4 bai3, 一万 yi2 wan4).
bool isDigit(const std::string& c) {
  return isOneOf(c, {"零", "〇", "一", "二", "三", "四", "五", "六", "七", "八", "九", "十", "两", "兩"});
}

bool isNumeral(const std::string& c) { return isDigit(c) || isOneOf(c, {"百", "千", "万", "萬", "亿", "億"}); }

// The tone a syllable is said with before sandhi: a neutral tone counts as the tone its
// character has when stressed, which for the measure words and suffixes that follow 一 and 不
// (个, 下, 是) is nearly always the fourth.
int underlyingTone(const ReadSyllable& s) {
  const int tone = toneOf(s.pinyin);
  return tone == 5 ? 4 : tone;
}

// 得 as a word of its own: "obtained" before 了 (得了第一名, de2), "must" after a person (我得走了,
// dei3), else the particle of degree and result after a verb (说得对, 唱得好, de5).
void readDe(std::vector<ReadSyllable>& clause, std::size_t i) {
  ReadSyllable& de = clause[i];
  if (i + 1 < clause.size() && isOneOf(clause[i + 1].character, {"了", "到"})) de.pinyin = "de2";
  else if (i > 0 && isOneOf(clause[i - 1].character, {"我", "你", "他", "她", "它", "您", "们", "們", "咱", "谁", "誰"})) de.pinyin = "dei3";
  else if (i > 0) de.pinyin = "de5";
}

void sandhiOfYi(std::vector<ReadSyllable>& clause, std::size_t i) {
  ReadSyllable& yi = clause[i];
  const ReadSyllable* before = i > 0 ? &clause[i - 1] : nullptr;
  const ReadSyllable* after = i + 1 < clause.size() ? &clause[i + 1] : nullptr;
  // Counting and ordinals keep the first tone: 第一, 十一, 一二三, 统一, 星期一, 一月, 一号.
  const bool counting = (before && (before->character == "第" || isNumeral(before->character))) ||
                        (after && (isDigit(after->character) || isOneOf(after->character, {"月", "号", "號"}))) ||
                        !after || (yi.wordEnd && !yi.wordStart);
  if (counting) return;
  if (before && before->character == after->character) {  // 看一看
    yi.pinyin = "yi5";
    return;
  }
  yi.pinyin = underlyingTone(*after) == 4 ? "yi2" : "yi4";
}

void sandhiOfBu(std::vector<ReadSyllable>& clause, std::size_t i) {
  ReadSyllable& bu = clause[i];
  if (i + 1 >= clause.size()) return;
  const ReadSyllable& after = clause[i + 1];
  if (i > 0 && clause[i - 1].character == after.character) {  // 是不是, 好不好
    bu.pinyin = "bu5";
    return;
  }
  if (toneOf(after.pinyin) == 4) bu.pinyin = "bu2";
}

}  // namespace

int toneOf(const std::string& pinyin) {
  return !pinyin.empty() && pinyin.back() >= '1' && pinyin.back() <= '5' ? pinyin.back() - '0' : 0;
}

std::string toneless(const std::string& pinyin) {
  std::string out;
  for (char c : pinyin)
    if (c < '0' || c > '9') out += c;
  return out;
}

std::string withTone(const std::string& pinyin, int tone) { return toneless(pinyin) + std::to_string(tone); }

void applyToneRules(std::vector<ReadSyllable>& clause) {
  for (std::size_t i = 0; i < clause.size(); ++i) {
    ReadSyllable& s = clause[i];
    if (s.fromPhrase) continue;
    const bool alone = s.wordStart && s.wordEnd;
    if (alone && isParticle(s.character) && toneOf(s.pinyin) != 5 && (s.character != "了" || toneless(s.pinyin) == "le") &&
        (!isOneOf(s.character, {"着", "著"}) || toneless(s.pinyin) == "zhe") && (s.character != "的" || toneless(s.pinyin) == "de"))
      s.pinyin = withTone(s.pinyin, 5);
    if (s.wordEnd && s.character == "得") readDe(clause, i);
    // 还 that ends a clause gives back (这本书要在两周以内还); "still" never ends one.
    if (alone && isOneOf(s.character, {"还", "還"}) && i + 1 == clause.size() && i > 0) s.pinyin = "huan2";
    // The second of a doubled kinship word or verb, in one word or two.
    if (i > 0 && clause[i - 1].character == s.character && reduplicatesNeutral(s.character) && !clause[i - 1].fromPhrase &&
        (s.wordEnd || !s.wordStart) && toneOf(s.pinyin) != 5 && (i < 2 || clause[i - 2].character != s.character))
      s.pinyin = withTone(s.pinyin, 5);
  }
  for (std::size_t i = 0; i < clause.size(); ++i) {
    if (clause[i].fromPhrase) continue;
    if (clause[i].character == "一" && toneless(clause[i].pinyin) == "yi") sandhiOfYi(clause, i);
    else if (clause[i].character == "不" && toneless(clause[i].pinyin) == "bu") sandhiOfBu(clause, i);
  }
}

}  // namespace avatara::speech
