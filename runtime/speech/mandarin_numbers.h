// Numbers written in digits inside Chinese text, as a Mandarin speaker reads them: amounts in
// characters with their units (325 → 三百二十五, 10 → 十, 2000 → 两千, 1005 → 一千零五, 2个 →
// 两个 but 2号 → 二号), decimals
// with 点 (3.5 → 三点五), percentages (50% → 百分之五十), and digit by digit where the digits
// are a name rather than an amount — years before 年 (2024年 → 二零二四年), and long numbers,
// ones with a leading zero and groups joined by hyphens, such as telephone numbers, where 1 is
// said 幺 (yao1).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace avatara::speech {

struct WrittenNumber {
  std::size_t length = 0;  // bytes of the text it was read from
  std::string chinese;     // the characters it is said as
};

// The number that starts at byte `at`, if one does (ASCII or full-width digits).
std::optional<WrittenNumber> readNumber(std::string_view text, std::size_t at);

// An amount in characters (0 ≤ n < 10¹⁶).
std::string chineseAmount(unsigned long long n);

}  // namespace avatara::speech
