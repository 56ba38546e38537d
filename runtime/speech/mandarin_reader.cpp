#include "runtime/speech/mandarin_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/core/utf8.h"
#include "runtime/speech/mandarin_numbers.h"
#include "runtime/speech/mandarin_tones.h"

namespace avatara::speech {

namespace {

// A phrase the reading dictionary has but the word list lacks counts as this often: rare, but
// more likely than its characters one by one.
constexpr double kPhraseFrequency = 50.0;

const char* asciiPunctuation(char32_t c) {
  switch (c) {
    case 0x3002: return ".";   // 。
    case 0xFF0E: return ".";   // ．
    case 0xFF0C: return ",";   // ，
    case 0x3001: return ",";   // 、
    case 0xFF01: return "!";   // ！
    case 0xFF1F: return "?";   // ？
    case 0xFF1B: return ";";   // ；
    case 0xFF1A: return ":";   // ：
    case 0x2026: return "...";  // …
    default: return nullptr;
  }
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// A Rime dictionary's body: "text<TAB>code[<TAB>weight]" after the YAML header's "...".
template <class Entry>
Status readRimeDictionary(const std::filesystem::path& file, const char* package, Entry&& entry) {
  auto read = readFileBounded(file, limits::kMaxDescriptionBytes, "a Rime dictionary");
  if (!read) return Error{read.error().message + std::string(" (a Rime .dict.yaml; Debian: ") + package + ")"};
  std::istringstream in(std::move(*read));
  std::string line;
  bool body = false;
  int number = 0;
  std::size_t entries = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!body) {
      body = line == "...";
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos || tab == 0) return errorAt(file.string(), number, "expected text<TAB>pinyin[<TAB>weight]");
    const std::size_t tab2 = line.find('\t', tab + 1);
    const std::string text = line.substr(0, tab);
    const std::string code = line.substr(tab + 1, tab2 == std::string::npos ? std::string::npos : tab2 - tab - 1);
    const char* weight = tab2 == std::string::npos ? nullptr : line.c_str() + tab2 + 1;
    entry(text, code, weight);
    ++entries;
  }
  if (!entries) return errorAt(file.string(), "holds no entries (is it a Rime .dict.yaml?)");
  return success();
}

}  // namespace

bool MandarinReader::hasHan(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = utf8::decode(text, i);
    if (utf8::isHan(c.value)) return true;
    i += c.length;
  }
  return false;
}

std::string MandarinReading::pinyin() const {
  std::string out;
  for (const ReadToken& t : tokens) {
    if (t.kind == ReadToken::Kind::Punctuation) {
      while (!out.empty() && out.back() == ' ') out.pop_back();
      out += t.pinyin;  // "hao3," as one would type it
      out += ' ';
    } else if (!t.pinyin.empty()) {
      if (!out.empty() && out.back() != ' ') out += ' ';
      out += t.pinyin;
      out += ' ';
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

Result<MandarinReader> MandarinReader::load(const ReadingFiles& files, std::shared_ptr<const ScriptConverter> scripts) {
  MandarinReader r;
  r.scripts_ = std::move(scripts);
  AVATARA_CHECK(readRimeDictionary(files.readings, "rime-data-terra-pinyin",
                                   [&](const std::string& text, const std::string& pinyin, const char* weight) {
                                     r.readings_[text].push_back({pinyin, weight ? std::atof(weight) : -1.0});
                                     r.longest_ = std::max(r.longest_, utf8::length(text));
                                   }));
  if (!files.words.empty()) {
    double total = 0;
    AVATARA_CHECK(readRimeDictionary(files.words, "rime-data-pinyin-simp",
                                     [&](const std::string& text, const std::string& pinyin, const char* weight) {
                                       const double f = weight ? std::max(0.0, std::atof(weight)) : 0.0;
                                       r.words_[text].push_back({pinyin, f});
                                       r.wordFrequency_[text] += f;
                                       total += f;
                                       r.longest_ = std::max(r.longest_, utf8::length(text));
                                     }));
    for (auto& [text, readings] : r.words_)
      std::stable_sort(readings.begin(), readings.end(), [](const WordReading& a, const WordReading& b) { return a.frequency > b.frequency; });
    r.logTotal_ = std::log(std::max(total, 1.0));
  }
  // A reading listed without a weight beside weighted ones has what they leave: Terra Pinyin
  // writes 法 "fa3" and "fa4 3%", and fa3 is the 97 %.
  for (auto& [text, readings] : r.readings_) {
    double given = 0;
    std::size_t unweighted = 0;
    for (const Reading& reading : readings) {
      if (reading.weight < 0) ++unweighted;
      else given += reading.weight;
    }
    if (!unweighted) continue;
    const double share = std::max(0.0, 100.0 - given) / double(unweighted);
    for (Reading& reading : readings)
      if (reading.weight < 0) reading.weight = share;
  }
  r.longest_ = std::min<std::size_t>(r.longest_, 8);  // longer entries are idioms the split never needs
  return r;
}

const std::vector<MandarinReader::Reading>* MandarinReader::readingsOf(const std::string& traditional, const std::string& simplified,
                                                                      const std::string& original) const {
  for (const std::string* key : {&traditional, &original, &simplified})
    if (auto it = readings_.find(*key); it != readings_.end()) return &it->second;
  return nullptr;
}

const MandarinReader::WordReading* MandarinReader::mostFrequent(const std::string& simplified) const {
  auto it = words_.find(simplified);
  return it == words_.end() || it->second.empty() ? nullptr : &it->second.front();
}

std::string MandarinReader::pinyin(std::string_view text) const {
  std::string out;
  for (const ReadToken& t : read(text).tokens)
    if (t.kind == ReadToken::Kind::Word || t.kind == ReadToken::Kind::Number) out += (out.empty() ? "" : " ") + t.pinyin;
    else if (t.kind == ReadToken::Kind::Punctuation) out += t.pinyin;
  return out;
}

MandarinReading MandarinReader::read(std::string_view text) const {
  MandarinReading out;
  const std::vector<utf8::CodePoint> points = utf8::codePoints(text);
  std::size_t k = 0;
  while (k < points.size()) {
    const utf8::CodePoint& c = points[k];
    if (utf8::isHan(c.value)) {
      std::size_t end = k;
      while (end < points.size() && utf8::isHan(points[end].value)) ++end;
      const std::size_t from = c.offset, to = end < points.size() ? points[end].offset : text.size();
      readHan(text.substr(from, to - from), from, out);
      k = end;
      continue;
    }
    if (const auto number = readNumber(text, c.offset)) {
      ReadToken t{ReadToken::Kind::Number, std::string(text.substr(c.offset, number->length)), {}, c.offset};
      MandarinReading spoken;
      readHan(number->chinese, 0, spoken);
      t.pinyin = spoken.pinyin();
      out.tokens.push_back(std::move(t));
      while (k < points.size() && points[k].offset < c.offset + number->length) ++k;
      continue;
    }
    const std::string written(text.substr(c.offset, c.length));
    if (const char* p = asciiPunctuation(c.value)) out.tokens.push_back({ReadToken::Kind::Punctuation, written, p, c.offset});
    else out.tokens.push_back({ReadToken::Kind::Other, written, written, c.offset});
    ++k;
  }
  // Neighbouring "Other" characters (Latin words, spaces) as one token each run.
  std::vector<ReadToken> merged;
  for (ReadToken& t : out.tokens) {
    if (t.kind == ReadToken::Kind::Other && !merged.empty() && merged.back().kind == ReadToken::Kind::Other) {
      merged.back().text += t.text;
      merged.back().pinyin += t.pinyin;
    } else {
      merged.push_back(std::move(t));
    }
  }
  out.tokens = std::move(merged);
  return out;
}

void MandarinReader::readHan(std::string_view original, std::size_t offset, MandarinReading& out) const {
  const std::vector<utf8::CodePoint> points = utf8::codePoints(original);
  const std::size_t n = points.size();
  std::vector<std::string> written(n), traditional(n), simplified(n);
  for (std::size_t i = 0; i < n; ++i) written[i] = std::string(original.substr(points[i].offset, points[i].length));
  traditional = simplified = written;
  if (scripts_) {
    // Phrase by phrase where the conversion keeps the characters' count, else one by one.
    const auto convert = [&](std::vector<std::string>& into, auto&& how) {
      const std::string whole = how(original);
      const std::vector<utf8::CodePoint> converted = utf8::codePoints(whole);
      if (converted.size() == n) {
        for (std::size_t i = 0; i < n; ++i) into[i] = whole.substr(converted[i].offset, converted[i].length);
      } else {
        for (std::size_t i = 0; i < n; ++i) into[i] = how(written[i]);
      }
    };
    convert(traditional, [&](std::string_view s) { return scripts_->toTraditional(s); });
    convert(simplified, [&](std::string_view s) { return scripts_->toSimplified(s); });
  }
  const auto join = [](const std::vector<std::string>& v, std::size_t i, std::size_t j) {
    std::string s;
    for (std::size_t k = i; k < j; ++k) s += v[k];
    return s;
  };

  // The most probable split into words: best[i] is the log-probability of the best split of
  // characters i..n, choice[i] the length of its first word.
  std::vector<double> best(n + 1, 0.0);
  std::vector<std::size_t> choice(n + 1, 1);
  for (std::size_t i = n; i-- > 0;) {
    best[i] = -1e300;
    for (std::size_t length = 1; length <= std::min(longest_, n - i); ++length) {
      const std::string s = join(simplified, i, i + length);
      double frequency = 0;
      if (auto it = wordFrequency_.find(s); it != wordFrequency_.end()) frequency = std::max(it->second, 1.0);
      else if (length > 1 && readingsOf(join(traditional, i, i + length), s, join(written, i, i + length))) frequency = kPhraseFrequency;
      else if (length == 1) frequency = 1.0;
      else continue;
      const double score = std::log(frequency) - logTotal_ + best[i + length];
      if (score > best[i]) {
        best[i] = score;
        choice[i] = length;
      }
    }
  }

  // A character's reading: of those whose syllable is `wanted` (the word list's, when it knows
  // the word), the dictionary's most frequent; where it weighs them alike, the one the word
  // list writes the character with most often.
  const auto readCharacter = [&](std::size_t m, const std::string& wanted) -> const Reading* {
    const std::vector<Reading>* candidates = readingsOf(traditional[m], simplified[m], written[m]);
    if (!candidates || candidates->empty()) return nullptr;
    const bool wantedListed = !wanted.empty() && std::any_of(candidates->begin(), candidates->end(),
                                                             [&](const Reading& o) { return toneless(o.pinyin) == wanted; });
    const auto characterFrequency = [&](const Reading& r) {
      auto it = words_.find(simplified[m]);
      if (it == words_.end()) return 0.0;
      for (const WordReading& wr : it->second)
        if (wr.pinyin == toneless(r.pinyin)) return wr.frequency;
      return 0.0;
    };
    const Reading* chosen = nullptr;
    for (const Reading& r : *candidates) {
      if (wantedListed && toneless(r.pinyin) != wanted) continue;
      if (!chosen || r.weight > chosen->weight || (r.weight == chosen->weight && characterFrequency(r) > characterFrequency(*chosen)))
        chosen = &r;
    }
    return chosen;
  };
  // A phrase's reading from the dictionary, when the word list writes the phrase with its
  // syllables (or does not know it). Where the dictionary lists several, each syllable counts
  // for the reading that gives it the character's most frequent reading, a neutral tone a
  // little more (the dictionary lists 東西 dong1 xi1 beside dong1 xi5 "thing"), and 一 and 不
  // for the one that spells their sandhi before the next syllable (不是 bu2 shi4).
  const auto readPhrase = [&](std::size_t i, std::size_t j, std::size_t wordStart, std::size_t wordEnd) -> std::vector<ReadSyllable> {
    const std::vector<Reading>* phrase = readingsOf(join(traditional, i, j), join(simplified, i, j), join(written, i, j));
    if (!phrase) return {};
    // The word list's spellings of the word, cut to this part of it.
    std::vector<std::string> spellings;
    if (auto it = words_.find(join(simplified, wordStart, wordEnd)); it != words_.end())
      for (const WordReading& wr : it->second) {
        const std::vector<std::string> syl = split(wr.pinyin);
        if (syl.size() != wordEnd - wordStart) continue;
        std::string part;
        for (std::size_t m = i; m < j; ++m) part += (part.empty() ? "" : " ") + syl[m - wordStart];
        spellings.push_back(part);
      }
    const Reading* chosen = nullptr;
    double chosenScore = -1;
    for (const Reading& r : *phrase) {
      const std::vector<std::string> syl = split(r.pinyin);
      if (syl.size() != j - i) continue;
      if (!spellings.empty() && std::find(spellings.begin(), spellings.end(), toneless(r.pinyin)) == spellings.end()) continue;
      double score = 0;
      for (std::size_t m = 0; m < syl.size(); ++m) {
        const int tone = toneOf(syl[m]);
        if (written[i + m] == "一" || written[i + m] == "不") {
          const int next = m + 1 < syl.size() ? toneOf(syl[m + 1]) : 0;
          const int sandhi = written[i + m] == "不" ? (next == 4 || next == 5 ? 2 : 4) : (next == 4 || next == 5 ? 2 : next ? 4 : 1);
          if (tone == sandhi) score += 1;
        } else if (tone == 5) {
          score += 1.25;
        } else if (const Reading* alone = readCharacter(i + m, {}); alone && alone->pinyin == syl[m]) {
          score += 1;
        }
      }
      if (score > chosenScore) {
        chosen = &r;
        chosenScore = score;
      }
    }
    if (!chosen) return {};
    const std::vector<std::string> syl = split(chosen->pinyin);
    std::vector<ReadSyllable> read;
    for (std::size_t m = 0; m < syl.size(); ++m) read.push_back({written[i + m], syl[m], true, false, false});
    return read;
  };

  std::vector<ReadSyllable> clause;
  std::vector<std::size_t> tokenOf;  // clause syllable → index of its word's token
  for (std::size_t i = 0; i < n; i += choice[i]) {
    const std::size_t j = i + choice[i];
    const WordReading* listed = mostFrequent(join(simplified, i, j));
    std::vector<std::string> wanted = listed ? split(listed->pinyin) : std::vector<std::string>{};
    if (wanted.size() != j - i) wanted.clear();
    const std::size_t tokenIndex = out.tokens.size();
    ReadToken token{ReadToken::Kind::Word, join(written, i, j), {}, offset + points[i].offset};

    // The whole word as a phrase; else its longest phrases from the left (很漂亮 is 很 and the
    // phrase 漂亮), and characters one by one between them.
    std::vector<ReadSyllable> syllables;
    for (std::size_t a = i; a < j;) {
      std::vector<ReadSyllable> piece;
      for (std::size_t b = j; b > a + 1 && piece.empty(); --b) piece = readPhrase(a, b, i, j);
      if (piece.empty()) {
        if (const Reading* r = readCharacter(a, wanted.empty() ? std::string() : wanted[a - i]))
          piece.push_back({written[a], r->pinyin, false, false, false});
        else
          out.unread.push_back({written[a], offset + points[a].offset});
        a += 1;
      } else {
        a += piece.size();
      }
      for (ReadSyllable& p : piece) syllables.push_back(std::move(p));
    }
    if (syllables.empty()) continue;
    syllables.front().wordStart = true;
    syllables.back().wordEnd = true;
    for (ReadSyllable& syllable : syllables) {
      clause.push_back(std::move(syllable));
      tokenOf.push_back(tokenIndex);
    }
    out.tokens.push_back(std::move(token));
  }
  applyToneRules(clause);
  for (std::size_t m = 0; m < clause.size(); ++m) {
    std::string& pinyin = out.tokens[tokenOf[m]].pinyin;
    if (!pinyin.empty()) pinyin += ' ';
    pinyin += clause[m].pinyin;
  }
}

}  // namespace avatara::speech
