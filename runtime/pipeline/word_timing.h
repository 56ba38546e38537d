// When each word is heard, from what the TTS engine reported while it spoke. Marks placed
// before each word are not enough: espeak-ng speaks an unstressed word together with the one
// before it ("I am", "that the", "on the") and fires the second word's mark at the end of the
// pair, which gave such words no length at all. Word events say where each spoken unit starts
// in the text; a unit that holds several of our words is shared out among them by their
// length, phoneme by phoneme, so every word starts on its own first sound. A word ends where
// the next one starts, or at the silence after it (a comma's pause, the sentence's end).
#pragma once

#include <cstddef>
#include <vector>

#include "runtime/speech/tts_engine.h"

namespace avatara::pipeline {

struct WordInText {
  std::size_t first = 0, length = 0;  // in characters of the request's text, from 0
};

struct WordSpan {
  double start = 0, end = 0;
  bool heard = false;  // false when no event told where the word is (it then starts where the previous ends)
};

// `events` as the engine gave them for one request (samples from its start); times are in
// seconds from `offset`, which is where the request's audio begins; `end` is where it stops.
std::vector<WordSpan> wordSpans(const std::vector<WordInText>& words, const speech::Speech& spoken, double offset, double end);

}  // namespace avatara::pipeline
