#include "runtime/speech/mandarin_numbers.h"

#include <array>

#include "runtime/core/utf8.h"

namespace avatara::speech {

namespace {

constexpr std::array<const char*, 10> kDigit = {"零", "一", "二", "三", "四", "五", "六", "七", "八", "九"};

// A digit at byte `i` (ASCII or full-width), its value and length.
std::optional<std::pair<int, std::size_t>> digitAt(std::string_view text, std::size_t i) {
  if (i >= text.size()) return std::nullopt;
  const utf8::CodePoint c = utf8::decode(text, i);
  if (c.value >= '0' && c.value <= '9') return std::pair{int(c.value - '0'), c.length};
  if (c.value >= 0xFF10 && c.value <= 0xFF19) return std::pair{int(c.value - 0xFF10), c.length};
  return std::nullopt;
}

// 0 < n < 10000, as the part of a larger number it is: `leadingZero` when a higher group came
// before and this one does not fill its thousands.
std::string group(unsigned n, bool inside) {
  static constexpr const char* kUnit[] = {"千", "百", "十", ""};
  const unsigned digits[] = {n / 1000, n / 100 % 10, n / 10 % 10, n % 10};
  std::string out;
  bool zero = false;
  bool started = false;
  for (int p = 0; p < 4; ++p) {
    const unsigned d = digits[p];
    if (d == 0) {
      zero = started || inside;
      continue;
    }
    if (zero) out += "零";
    zero = false;
    // 十 alone at the head of a number (10–19 are 十, 十一...), 两 before 千 at its head.
    if (!(p == 2 && d == 1 && !started && !inside)) out += (d == 2 && p == 0 && !started && !inside) ? "两" : kDigit[d];
    out += kUnit[p];
    started = true;
  }
  return out;
}

// Measure words and units before which 2 is 两 (两个, 两点, 两年), not the ordinals 二月, 二号, 二楼.
bool countsWith(std::string_view rest) {
  static constexpr std::string_view kMeasures[] = {"个", "個", "本", "张", "張", "只", "隻", "件", "位", "次", "天", "年", "点", "點",
                                                   "岁", "歲", "块", "塊", "条", "條", "种", "種", "家", "杯", "瓶", "双", "雙", "份",
                                                   "台", "辆", "輛", "篇", "首", "部", "节", "節", "分", "小", "周", "週", "遍", "口",
                                                   "间", "間", "座", "封", "盒", "斤", "公", "米", "倍", "些", "层", "層", "场", "場"};
  for (std::string_view m : kMeasures)
    if (rest.substr(0, m.size()) == m) return true;
  return false;
}

// The digits from byte `i` on, appended to `digits`; gives the byte after them.
std::size_t readDigits(std::string_view text, std::size_t i, std::string& digits) {
  while (auto d = digitAt(text, i)) {
    digits += char('0' + d->first);
    i += d->second;
  }
  return i;
}

std::string digitByDigit(std::string_view digits, bool phone) {
  std::string out;
  for (char d : digits) out += phone && d == '1' ? "幺" : kDigit[d - '0'];
  return out;
}

}  // namespace

std::string chineseAmount(unsigned long long n) {
  if (n == 0) return "零";
  static constexpr const char* kGroupUnit[] = {"", "万", "亿", "万亿"};
  std::array<unsigned, 4> groups{};
  for (int g = 0; g < 4; ++g, n /= 10000) groups[g] = unsigned(n % 10000);
  std::string out;
  bool higher = false, gap = false;
  for (int g = 3; g >= 0; --g) {
    if (groups[g] == 0) {
      gap = higher;
      continue;
    }
    if (gap || (higher && groups[g] < 1000)) out += "零";
    std::string part = group(groups[g], higher);
    if (part.rfind("零", 0) == 0) part = part.substr(std::string("零").size());  // the 零 is already said
    out += part;
    out += kGroupUnit[g];
    higher = true;
    gap = false;
  }
  return out;
}

std::optional<WrittenNumber> readNumber(std::string_view text, std::size_t at) {
  std::string digits;
  std::size_t i = readDigits(text, at, digits);
  if (digits.empty()) return std::nullopt;
  WrittenNumber number;
  // Groups joined by hyphens are a telephone or account number: 010-6512-3456.
  if (i + 1 < text.size() && text[i] == '-' && digitAt(text, i + 1)) {
    while (i + 1 < text.size() && text[i] == '-' && digitAt(text, i + 1)) i = readDigits(text, i + 1, digits);
    number.chinese = digitByDigit(digits, true);
    number.length = i - at;
    return number;
  }
  // A decimal part: "3.5" → 三点五.
  std::string fraction;
  if (i + 1 < text.size() && text[i] == '.' && digitAt(text, i + 1)) i = readDigits(text, i + 1, fraction);
  const std::string_view rest = text.substr(i);
  const bool percent = !rest.empty() && (rest[0] == '%' || rest.rfind("％", 0) == 0);
  const bool year = fraction.empty() && digits.size() == 4 && rest.rfind("年", 0) == 0;
  // Beyond 16 digits (9999万亿) there is no amount to say, with a fraction or not: digit by digit.
  const bool name = (fraction.empty() && !percent && (digits.size() >= 7 || (digits.size() > 1 && digits[0] == '0'))) ||
                    digits.size() > 16;
  if (year) {
    number.chinese = digitByDigit(digits, false);
  } else if (name) {
    number.chinese = digitByDigit(digits, true);
    if (!fraction.empty()) number.chinese += "点" + digitByDigit(fraction, false);
    if (percent) number.chinese = "百分之" + number.chinese;
  } else {
    number.chinese = fraction.empty() && !percent && digits == "2" && countsWith(rest) ? "两" : chineseAmount(std::stoull(digits));
    if (!fraction.empty()) number.chinese += "点" + digitByDigit(fraction, false);
    if (percent) number.chinese = "百分之" + number.chinese;
  }
  if (percent) i += rest[0] == '%' ? 1 : std::string("％").size();
  number.length = i - at;
  return number;
}

}  // namespace avatara::speech
