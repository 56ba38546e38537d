// Code points of UTF-8 text, for readers that must count characters rather than bytes (Chinese
// text, where one character is three bytes). Malformed bytes are taken one at a time as
// themselves, so no input stops a reader.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace avatara::utf8 {

struct CodePoint {
  char32_t value = 0;
  std::size_t offset = 0;  // in bytes, from the start of the text
  std::size_t length = 1;  // in bytes
};

// The code point at byte `i` and its length in bytes.
inline CodePoint decode(std::string_view s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  std::size_t length = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 1;
  if (i + length > s.size()) length = 1;
  if (length == 1) return {b, i, 1};
  char32_t c = b & (0x7F >> length);
  for (std::size_t k = 1; k < length; ++k) {
    const auto next = static_cast<unsigned char>(s[i + k]);
    if ((next & 0xC0) != 0x80) return {b, i, 1};
    c = (c << 6) | (next & 0x3F);
  }
  return {c, i, length};
}

inline std::vector<CodePoint> codePoints(std::string_view s) {
  std::vector<CodePoint> out;
  for (std::size_t i = 0; i < s.size(); i += out.back().length) out.push_back(decode(s, i));
  return out;
}

inline std::size_t length(std::string_view s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); i += decode(s, i).length) ++n;
  return n;
}

// The 1-based line and column, in characters, of byte `offset` of `text`, as editors count.
struct LineColumn {
  std::size_t line = 1, column = 1;
};
inline LineColumn lineColumn(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, offset);
  LineColumn at;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
    if (before[i] == '\n') {
      ++at.line;
      lineStart = i + 1;
    }
  at.column = 1 + length(before.substr(lineStart));
  return at;
}

// A CJK unified ideograph (with the extensions and compatibility block).
inline bool isHan(char32_t c) {
  return (c >= 0x4E00 && c <= 0x9FFF) || (c >= 0x3400 && c <= 0x4DBF) || (c >= 0x20000 && c <= 0x2EBEF) ||
         (c >= 0xF900 && c <= 0xFAFF) || c == 0x3007;  // 〇
}

inline std::string encode(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
  return out;
}

}  // namespace avatara::utf8
