// What the frame classifier hears (recorded speech without a transcript, paper 4.5: "speech is
// first segmented into frames"): every 10 ms, a 25 ms Hamming window of 16 kHz sound, its power
// spectrum (Eigen's FFT), 26 mel bands and the frame's log energy, in logarithms, each normalised
// over the recording (mean 0, variance 1) so loudness and microphone matter less than the shape
// of the spectrum; and the spectrum's flatness as it is.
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

std::vector<FrameFeatures> frameFeatures(std::span<const std::int16_t> samples);

}  // namespace avatara::speech
