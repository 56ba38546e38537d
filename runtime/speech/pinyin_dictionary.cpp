#include "runtime/speech/pinyin_dictionary.h"

#include <fstream>
#include <vector>

namespace avatara::speech {

namespace {

// The code point at `i` and its length in bytes (1 for a malformed byte).
char32_t decode(std::string_view s, std::size_t i, std::size_t& length) {
  const auto b = static_cast<unsigned char>(s[i]);
  length = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 1;
  if (i + length > s.size()) length = 1;
  if (length == 1) return b;
  char32_t c = b & (0x7F >> length);
  for (std::size_t k = 1; k < length; ++k) c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
  return c;
}

bool isHan(char32_t c) {
  return (c >= 0x4E00 && c <= 0x9FFF) || (c >= 0x3400 && c <= 0x4DBF) || (c >= 0x20000 && c <= 0x2EBEF) ||
         (c >= 0xF900 && c <= 0xFAFF);
}

const char* asciiPunctuation(char32_t c) {
  switch (c) {
    case 0x3002: return ".";   // 。
    case 0xFF0C: return ",";   // ，
    case 0x3001: return ",";   // 、
    case 0xFF01: return "!";   // ！
    case 0xFF1F: return "?";   // ？
    case 0xFF1B: return ";";   // ；
    case 0xFF1A: return ":";   // ：
    default: return nullptr;
  }
}

}  // namespace

bool PinyinDictionary::hasHan(std::string_view utf8) {
  for (std::size_t i = 0, n = 0; i < utf8.size(); i += n)
    if (isHan(decode(utf8, i, n))) return true;
  return false;
}

Result<PinyinDictionary> PinyinDictionary::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return errorAt(file.string(), "cannot be read (a Rime pinyin dictionary; Debian: rime-data-terra-pinyin)");
  PinyinDictionary d;
  std::string line;
  bool body = false;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!body) {
      body = line == "...";  // the YAML header ends here
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos || tab == 0) return errorAt(file.string(), number, "expected text<TAB>pinyin[<TAB>weight]");
    const std::size_t tab2 = line.find('\t', tab + 1);
    const std::string text = line.substr(0, tab);
    const std::string pinyin = line.substr(tab + 1, tab2 == std::string::npos ? std::string::npos : tab2 - tab - 1);
    double weight = 100.0;  // phrases carry no weight: the only reading
    if (tab2 != std::string::npos) weight = std::atof(line.c_str() + tab2 + 1);
    std::size_t characters = 0;
    for (std::size_t i = 0, n = 0; i < text.size(); i += n, ++characters) decode(text, i, n);
    auto [it, added] = d.readings_.try_emplace(text, Reading{pinyin, weight});
    if (!added && weight > it->second.weight) it->second = {pinyin, weight};
    d.longest_ = std::max(d.longest_, characters);
  }
  if (d.readings_.empty()) return errorAt(file.string(), "holds no readings (is it a Rime .dict.yaml?)");
  return d;
}

std::string PinyinDictionary::toPinyin(std::string_view utf8, std::size_t* unknown) const {
  // Code point boundaries first, then greedy longest matches over runs of Han characters.
  std::vector<std::size_t> starts;
  std::vector<bool> han;
  for (std::size_t i = 0, n = 0; i < utf8.size(); i += n) {
    starts.push_back(i);
    han.push_back(isHan(decode(utf8, i, n)));
  }
  starts.push_back(utf8.size());
  std::string out;
  const auto separate = [&] {
    if (!out.empty() && out.back() != ' ') out += ' ';
  };
  std::size_t k = 0;
  while (k + 1 < starts.size()) {
    if (!han[k]) {
      std::size_t n = 0;
      const char32_t c = decode(utf8, starts[k], n);
      if (const char* p = asciiPunctuation(c)) {
        while (!out.empty() && out.back() == ' ') out.pop_back();  // "hao3," as one would type it
        out += p;
        out += ' ';
      } else {
        out.append(utf8.substr(starts[k], n));
      }
      ++k;
      continue;
    }
    bool matched = false;
    for (std::size_t length = std::min(longest_, starts.size() - 1 - k); length >= 1 && !matched; --length) {
      bool allHan = true;
      for (std::size_t m = k; m < k + length; ++m) allHan = allHan && han[m];
      if (!allHan) continue;
      auto it = readings_.find(std::string(utf8.substr(starts[k], starts[k + length] - starts[k])));
      if (it == readings_.end()) continue;
      separate();
      out += it->second.pinyin;
      out += ' ';
      k += length;
      matched = true;
    }
    if (!matched) {
      if (unknown) ++*unknown;
      ++k;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace avatara::speech
