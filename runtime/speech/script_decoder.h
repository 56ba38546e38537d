// Recorded speech lip-synced live with its script: the frame classifier's viseme probabilities
// (frame_classifier.h) decoded against the visemes the transcript says, in their order, rather
// than over all 20 freely. A forced alignment of our own: pocketsphinx aligns a whole recording
// (plugins/pocketsphinx), but its best path part-way through an utterance races ahead through the
// transcript, fitting phones into a frame or two, so it cannot say early what it will settle on.
// Here every frame's probabilities already weigh each viseme, and the script only decides which
// may come next: each viseme lasts at least kMinimumVisemeFrames, the rest mouth between words
// (and before and after them) may be skipped, and each b, p or m of the script closes the lips.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "runtime/speech/frame_classifier.h"
#include "runtime/speech/phoneme_map.h"

namespace avatara::speech {

struct ScriptedViseme {
  int viseme = kNeutralViseme;
  bool optional = false;  // the rest between words: the voice may run them together
};

// The script of words given as their visemes (each word's visemes in order, a run of one viseme
// once): a rest that may be skipped before, between and after the words.
std::vector<ScriptedViseme> scriptOf(const std::vector<std::vector<int>>& words);

// Viterbi over the script's places, a frame decided once `lag` more have come; the same
// interface as VisemeDecoder.
class ScriptDecoder {
 public:
  explicit ScriptDecoder(std::vector<ScriptedViseme> script, std::size_t lag = kWholeRecording,
                         std::size_t minimum = kMinimumVisemeFrames);
  void push(const VisemeLogProbabilities& logp, std::vector<int>& decided);
  void finish(std::vector<int>& decided);

 private:
  void trace(std::size_t to, bool final, std::vector<int>& decided);
  std::vector<ScriptedViseme> script_;
  std::size_t lag_, m_;
  std::vector<float> score_, next_;
  std::deque<std::vector<std::uint32_t>> back_;
  std::size_t frames_ = 0, decided_ = 0;
};

}  // namespace avatara::speech
