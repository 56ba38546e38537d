// Recorded speech without a transcript, the paper's way (4.5): "speech is first segmented into
// frames. For each frame most probable viseme is determined." Each 10 ms frame's features
// (frame_features.h), with the five frames either side, go through a small neural network (one
// hidden layer, plain C++ on Eigen) that gives the probability of each of the 20 visemes; a
// Viterbi pass over those with a cost for changing viseme and a minimum of 30 ms in each then
// chooses the sequence, so the mouth does not chatter. The network is trained on speech
// espeak-ng synthesises with its own phoneme times (avatara-train-visemes, `make train`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/speech/frame_features.h"

namespace avatara::speech {

inline constexpr std::size_t kContextFrames = 5;  // each side
inline constexpr std::size_t kVisemeClasses = 20;

struct ClassifiedSegment {
  int viseme = 20;
  double start = 0, end = 0;
};

class FrameClassifier {
 public:
  // A network of `hidden` units, weights drawn from `seed`.
  static FrameClassifier untrained(std::size_t hidden, std::uint32_t seed);
  static Result<FrameClassifier> load(const std::filesystem::path& file);
  Status save(const std::filesystem::path& file) const;

  // Per frame, the log probability of each viseme (index v - 1).
  std::vector<std::array<float, kVisemeClasses>> logProbabilities(const std::vector<FrameFeatures>& frames) const;
  // The visemes of a recording (16 kHz mono), decoded with the minimum duration and the cost of
  // a change.
  std::vector<ClassifiedSegment> classify(std::span<const std::int16_t> samples) const;

  // One pass of minibatch gradient descent over frames and their visemes (1..20); returns the
  // mean cross-entropy.
  double trainEpoch(const std::vector<std::vector<FrameFeatures>>& recordings, const std::vector<std::vector<int>>& labels,
                    double rate, std::uint32_t seed);

  std::size_t inputs() const { return inputs_; }
  std::size_t hidden() const { return hidden_; }

 private:
  FrameClassifier() = default;
  void input(const std::vector<FrameFeatures>& frames, std::size_t at, float* out) const;
  std::size_t inputs_ = (2 * kContextFrames + 1) * kFrameFeatures, hidden_ = 0;
  std::vector<float> w1_, b1_, w2_, b2_;  // hidden × inputs, hidden, classes × hidden, classes
};

// The most probable viseme sequence: a change of viseme costs `change` (log), each lasts at least
// `minimum` frames.
std::vector<int> decodeVisemes(const std::vector<std::array<float, kVisemeClasses>>& logProbabilities, float change = -4.0f,
                               std::size_t minimum = 3);

}  // namespace avatara::speech
