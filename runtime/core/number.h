// Numbers from users — flags, XML attributes, file fields — read the same way everywhere: the
// whole text must be the number (no trailing junk), in the C locale, and finite; NaN and
// infinities are refused because every range check `x < lo || x > hi` lets NaN through.
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <type_traits>

namespace avatara {

// True and `out` set when `text` is a whole finite number of T (float, double or an integer).
// A leading '+' is accepted, as people write it. Inline: the BVH reader calls it per channel.
template <typename T>
inline bool parseNumber(std::string_view text, T& out) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  if (text.empty()) return false;
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(value)) return false;
  out = value;
  return true;
}

// Also within [lo, hi]; `out` is left alone otherwise.
template <typename T>
inline bool parseNumber(std::string_view text, T& out, double lo, double hi) {
  T value{};
  if (!parseNumber(text, value) || double(value) < lo || double(value) > hi) return false;
  out = value;
  return true;
}

template <typename T>
inline std::optional<T> toNumber(std::string_view text) {
  T value{};
  if (!parseNumber(text, value)) return std::nullopt;
  return value;
}

}  // namespace avatara
