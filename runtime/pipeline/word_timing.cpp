#include "runtime/pipeline/word_timing.h"

#include <algorithm>
#include <cmath>

namespace avatara::pipeline {

namespace {

// Silence between words: espeak-ng's pauses. "_|" is only a syllable boundary in Mandarin.
bool isSilence(const std::string& phoneme) { return phoneme == "_" || phoneme == "_:" || phoneme == "_!" || phoneme == "_!!"; }

}  // namespace

std::vector<WordSpan> wordSpans(const std::vector<WordInText>& words, const speech::Speech& spoken, double offset, double end) {
  std::vector<WordSpan> spans(words.size());
  if (words.empty()) return spans;
  const auto at = [&](const speech::SpeechEvent& e) { return offset + spoken.seconds(e.sample); };

  // The word each word event starts (events are 1-based character positions), and where.
  std::vector<std::ptrdiff_t> unitOf(words.size(), -1);  // word → index of the unit it is spoken in
  std::vector<double> unitStart;
  std::vector<std::size_t> unitFirstWord;
  for (const speech::SpeechEvent& e : spoken.events) {
    if (e.kind != speech::SpeechEventKind::Word) continue;
    const std::size_t position = std::size_t(std::max(e.textPosition - 1, 0));
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (position < words[i].first || position >= words[i].first + std::max<std::size_t>(words[i].length, 1)) continue;
      if (unitOf[i] < 0) {
        unitOf[i] = std::ptrdiff_t(unitStart.size());
        unitStart.push_back(at(e));
        unitFirstWord.push_back(i);
      }
      break;
    }
  }
  // Words without an event of their own are spoken in the unit of the word before them.
  for (std::size_t i = 1; i < words.size(); ++i)
    if (unitOf[i] < 0) unitOf[i] = unitOf[i - 1];

  std::vector<std::pair<double, std::string>> phonemes;
  for (const speech::SpeechEvent& e : spoken.events)
    if (e.kind == speech::SpeechEventKind::Phoneme) phonemes.emplace_back(at(e), e.name);

  for (std::size_t u = 0; u < unitStart.size(); ++u) {
    const double from = unitStart[u];
    const double to = u + 1 < unitStart.size() ? unitStart[u + 1] : end;
    std::vector<std::size_t> members;
    for (std::size_t i = unitFirstWord[u]; i < words.size() && unitOf[i] == std::ptrdiff_t(u); ++i) members.push_back(i);
    spans[members.front()].start = from;
    spans[members.front()].heard = true;
    if (members.size() == 1) continue;
    // Share the unit's sounds out by the words' lengths, at least one sound each.
    std::vector<double> sounds;
    for (const auto& [t, name] : phonemes)
      if (t >= from - 1e-9 && t < to - 1e-9 && !isSilence(name) && name != "_|") sounds.push_back(t);
    double total = 0;
    for (std::size_t i : members) total += double(std::max<std::size_t>(words[i].length, 1));
    double before = 0;
    for (std::size_t k = 1; k < members.size(); ++k) {
      before += double(std::max<std::size_t>(words[members[k - 1]].length, 1));
      if (sounds.size() < members.size()) break;  // too few sounds to share: the marks' times below
      std::size_t first = std::size_t(std::lround(before / total * double(sounds.size())));
      first = std::clamp<std::size_t>(first, k, sounds.size() - (members.size() - k));
      spans[members[k]].start = sounds[first];
      spans[members[k]].heard = true;
    }
  }
  // Unheard words start where the previous word starts (they have no sound of their own);
  // starts never go back.
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (!spans[i].heard) spans[i].start = i ? spans[i - 1].start : offset;
    if (i) spans[i].start = std::max(spans[i].start, spans[i - 1].start);
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    const double next = i + 1 < words.size() ? spans[i + 1].start : end;
    double stop = next;
    // A silence before the next word ends this one.
    for (const auto& [t, name] : phonemes)
      if (t > spans[i].start + 1e-9 && t < next - 1e-9 && isSilence(name)) {
        stop = t;
        break;
      }
    spans[i].end = std::max(stop, spans[i].start);
  }
  return spans;
}

}  // namespace avatara::pipeline
