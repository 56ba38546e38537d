// What the frame classifier hears (recorded speech without a transcript, paper 4.5: "speech is
// first segmented into frames"): every 10 ms, a 25 ms Hamming window of 16 kHz sound, its power
// spectrum (Eigen's FFT), 26 mel bands and the frame's log energy, in logarithms, each normalised
// (mean 0, variance 1) so loudness and microphone matter less than the shape of the spectrum;
// and the spectrum's flatness as it is. The normalisation runs with the sound — each frame by
// what was heard up to it, starting from a prior the classifier was trained with — so a live
// feed, heard in chunks, gets exactly the features the whole recording would.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace avatara::speech {

inline constexpr int kFeatureRate = 16000;      // samples per second the features are made from
inline constexpr double kFrameSeconds = 0.01;   // one frame every 10 ms
inline constexpr std::size_t kMelBands = 26;
// and the log energy, and the spectrum's flatness (near 1 for noise, low for a voice's
// harmonics), which is kept as it is: normalised, a recording of noise alone would look like
// the contrasts of speech.
inline constexpr std::size_t kFrameFeatures = kMelBands + 2;
using FrameFeatures = std::array<float, kFrameFeatures>;

// Typical features (each dimension's mean and deviation over the training speech): where the
// running normalisation starts.
struct FeaturePrior {
  FrameFeatures mean{}, deviation{};
  static FeaturePrior neutral();  // mean 0, deviation 1: the raw features
  static FeaturePrior of(const std::vector<std::vector<FrameFeatures>>& raw);
};

// Features frame by frame as sound arrives, in any chunks.
class FeatureStream {
 public:
  // `normalise` false: the raw features (for measuring a prior).
  explicit FeatureStream(const FeaturePrior& prior = FeaturePrior::neutral(), bool normalise = true);
  // Appends every frame whose window is complete.
  void push(std::span<const std::int16_t> samples, std::vector<FrameFeatures>& out);
  std::size_t frames() const { return frames_; }

 private:
  void normalise(FrameFeatures& f);
  void frameWhatIsPending(std::vector<FrameFeatures>& out);
  std::vector<float> pending_;  // samples not yet past a frame's start, and the last one before
  float previous_ = 0.0f;       // the sample before pending_'s first, for the pre-emphasis
  std::size_t frames_ = 0;
  bool normalise_;
  std::array<double, kFrameFeatures> mean_{}, square_{};
};

// A whole recording's features.
std::vector<FrameFeatures> frameFeatures(std::span<const std::int16_t> samples, const FeaturePrior& prior = FeaturePrior::neutral(),
                                         bool normalise = true);

}  // namespace avatara::speech
