#include "runtime/speech/frame_features.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <unsupported/Eigen/FFT>

namespace avatara::speech {

namespace {

constexpr std::size_t kWindow = 400;  // 25 ms at 16 kHz
constexpr std::size_t kHop = 160;     // 10 ms
constexpr std::size_t kFft = 512;

double melOf(double hz) { return 2595.0 * std::log10(1.0 + hz / 700.0); }
double hzOf(double mel) { return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0); }

// Triangular filters evenly spaced on the mel scale from 60 Hz to 7600 Hz, as FFT bin weights.
const std::vector<std::vector<std::pair<std::size_t, float>>>& melFilters() {
  static const auto filters = [] {
    std::vector<std::vector<std::pair<std::size_t, float>>> out(kMelBands);
    const double low = melOf(60.0), high = melOf(7600.0);
    std::vector<double> edges(kMelBands + 2);
    for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = hzOf(low + (high - low) * double(i) / double(kMelBands + 1));
    for (std::size_t b = 0; b < kMelBands; ++b)
      for (std::size_t k = 0; k <= kFft / 2; ++k) {
        const double hz = double(k) * kFeatureRate / double(kFft);
        double w = 0;
        if (hz > edges[b] && hz <= edges[b + 1]) w = (hz - edges[b]) / (edges[b + 1] - edges[b]);
        else if (hz > edges[b + 1] && hz < edges[b + 2]) w = (edges[b + 2] - hz) / (edges[b + 2] - edges[b + 1]);
        if (w > 0) out[b].push_back({k, float(w)});
      }
    return out;
  }();
  return filters;
}

}  // namespace

std::vector<FrameFeatures> frameFeatures(std::span<const std::int16_t> samples) {
  std::vector<FrameFeatures> frames;
  if (samples.size() < kWindow) return frames;
  static const std::vector<float> hamming = [] {
    std::vector<float> w(kWindow);
    for (std::size_t i = 0; i < kWindow; ++i) w[i] = float(0.54 - 0.46 * std::cos(2.0 * M_PI * double(i) / double(kWindow - 1)));
    return w;
  }();
  Eigen::FFT<float> fft;
  std::vector<float> window(kFft, 0.0f);
  std::vector<std::complex<float>> spectrum;
  std::vector<float> power(kFft / 2 + 1);
  const auto& filters = melFilters();
  for (std::size_t start = 0; start + kWindow <= samples.size(); start += kHop) {
    double energy = 0;
    float previous = start > 0 ? float(samples[start - 1]) : 0.0f;
    for (std::size_t i = 0; i < kWindow; ++i) {
      // Pre-emphasis (0.97) lifts the high frequencies where consonants live.
      const float x = float(samples[start + i]);
      const float emphasised = x - 0.97f * previous;
      previous = x;
      window[i] = emphasised * hamming[i] / 32768.0f;
      energy += double(window[i]) * window[i];
    }
    fft.fwd(spectrum, window);
    for (std::size_t k = 0; k <= kFft / 2; ++k) power[k] = std::norm(spectrum[k]);
    FrameFeatures f{};
    for (std::size_t b = 0; b < kMelBands; ++b) {
      double sum = 1e-10;
      for (const auto& [k, w] : filters[b]) sum += double(w) * power[k];
      f[b] = float(std::log(sum));
    }
    f[kMelBands] = float(std::log(energy + 1e-10));
    // Flatness over the voice's band (bins of 100 Hz to 4 kHz): geometric over arithmetic mean.
    double logSum = 0, sum = 0;
    std::size_t bins = 0;
    for (std::size_t k = 3; k <= 128; ++k, ++bins) logSum += std::log(double(power[k]) + 1e-12), sum += power[k];
    f[kMelBands + 1] = float(std::exp(logSum / double(bins)) / (sum / double(bins) + 1e-12));
    frames.push_back(f);
  }
  // Over the whole recording, the bands and the energy to mean 0 and variance 1.
  for (std::size_t d = 0; d <= kMelBands; ++d) {
    double mean = 0, square = 0;
    for (const auto& f : frames) mean += f[d], square += double(f[d]) * f[d];
    mean /= double(frames.size());
    const double deviation = std::sqrt(std::max(1e-8, square / double(frames.size()) - mean * mean));
    for (auto& f : frames) f[d] = float((f[d] - mean) / deviation);
  }
  return frames;
}

}  // namespace avatara::speech
