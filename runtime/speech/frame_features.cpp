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

namespace {

// The running normalisation: the prior counts as this many frames, and the memory is at most
// this long (a live feed that goes on for hours follows its room and its speaker).
constexpr double kPriorFrames = 100;   // 1 s
constexpr double kMemoryFrames = 1500; // 15 s

// One frame's raw features from its window of kWindow samples (and the sample before it).
FrameFeatures rawFeatures(const float* samples, float previous) {
  static const std::vector<float> hamming = [] {
    std::vector<float> w(kWindow);
    for (std::size_t i = 0; i < kWindow; ++i) w[i] = float(0.54 - 0.46 * std::cos(2.0 * M_PI * double(i) / double(kWindow - 1)));
    return w;
  }();
  thread_local Eigen::FFT<float> fft;
  thread_local std::vector<float> window(kFft, 0.0f);
  thread_local std::vector<std::complex<float>> spectrum;
  thread_local std::vector<float> power(kFft / 2 + 1);
  const auto& filters = melFilters();
  double energy = 0;
  for (std::size_t i = 0; i < kWindow; ++i) {
    // Pre-emphasis (0.97) lifts the high frequencies where consonants live.
    const float x = samples[i];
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
  return f;
}

}  // namespace

FeaturePrior FeaturePrior::neutral() {
  FeaturePrior p;
  p.deviation.fill(1.0f);
  return p;
}

FeaturePrior FeaturePrior::of(const std::vector<std::vector<FrameFeatures>>& raw) {
  std::array<double, kFrameFeatures> mean{}, square{};
  double n = 0;
  for (const auto& recording : raw)
    for (const FrameFeatures& f : recording) {
      for (std::size_t d = 0; d < kFrameFeatures; ++d) mean[d] += f[d], square[d] += double(f[d]) * f[d];
      n += 1;
    }
  FeaturePrior p = neutral();
  if (n == 0) return p;
  for (std::size_t d = 0; d <= kMelBands; ++d) {
    p.mean[d] = float(mean[d] / n);
    p.deviation[d] = float(std::sqrt(std::max(1e-8, square[d] / n - (mean[d] / n) * (mean[d] / n))));
  }
  return p;
}

FeatureStream::FeatureStream(const FeaturePrior& prior, bool normalise) : normalise_(normalise) {
  for (std::size_t d = 0; d < kFrameFeatures; ++d)
    mean_[d] = prior.mean[d], square_[d] = double(prior.mean[d]) * prior.mean[d] + double(prior.deviation[d]) * prior.deviation[d];
}

void FeatureStream::normalise(FrameFeatures& f) {
  // The bands and the energy, by what has been heard so far (this frame too); the flatness as it is.
  const double w = 1.0 / std::min(double(frames_) + kPriorFrames, kMemoryFrames);
  for (std::size_t d = 0; d <= kMelBands; ++d) {
    mean_[d] += w * (f[d] - mean_[d]);
    square_[d] += w * (double(f[d]) * f[d] - square_[d]);
    const double deviation = std::sqrt(std::max(1e-8, square_[d] - mean_[d] * mean_[d]));
    f[d] = float((f[d] - mean_[d]) / deviation);
  }
}

void FeatureStream::push(std::span<const std::int16_t> samples, std::vector<FrameFeatures>& out) {
  // A second at a time, so an hour's recording pushed at once holds only a second of samples.
  constexpr std::size_t kChunk = kFeatureRate;
  for (std::size_t at = 0; at < samples.size(); at += kChunk) {
    const auto chunk = samples.subspan(at, std::min(kChunk, samples.size() - at));
    pending_.insert(pending_.end(), chunk.begin(), chunk.end());
    frameWhatIsPending(out);
  }
}

void FeatureStream::frameWhatIsPending(std::vector<FrameFeatures>& out) {
  std::size_t start = 0;
  while (start + kWindow <= pending_.size()) {
    FrameFeatures f = rawFeatures(pending_.data() + start, start > 0 ? pending_[start - 1] : previous_);
    if (normalise_) normalise(f);
    ++frames_;
    out.push_back(f);
    start += kHop;
  }
  // Keep what the next frames need: from the next frame's start on.
  if (start > 0) {
    previous_ = pending_[start - 1];
    pending_.erase(pending_.begin(), pending_.begin() + std::ptrdiff_t(start));
  }
}

std::vector<FrameFeatures> frameFeatures(std::span<const std::int16_t> samples, const FeaturePrior& prior, bool normalise) {
  std::vector<FrameFeatures> frames;
  frames.reserve(samples.size() / kHop + 1);
  FeatureStream stream(prior, normalise);
  stream.push(samples, frames);
  return frames;
}

}  // namespace avatara::speech
