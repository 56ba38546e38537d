#include "runtime/speech/frame_classifier.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

#include <Eigen/Dense>

#include "runtime/core/atomic_file.h"
#include "runtime/core/file_reading.h"
#include "runtime/core/number.h"

namespace avatara::speech {

namespace {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXf;

constexpr const char* kMagic = "avatara-viseme-classifier";

}  // namespace

FrameClassifier FrameClassifier::untrained(std::size_t hidden, std::uint32_t seed) {
  FrameClassifier c;
  c.hidden_ = hidden;
  std::mt19937 random(seed);
  std::normal_distribution<float> first(0.0f, std::sqrt(2.0f / float(c.inputs_))), second(0.0f, std::sqrt(2.0f / float(hidden)));
  c.w1_.resize(hidden * c.inputs_);
  for (float& w : c.w1_) w = first(random);
  c.b1_.assign(hidden, 0.0f);
  c.w2_.resize(kVisemeClasses * hidden);
  for (float& w : c.w2_) w = second(random);
  c.b2_.assign(kVisemeClasses, 0.0f);
  return c;
}

Result<FrameClassifier> FrameClassifier::load(const std::filesystem::path& file) {
  AVATARA_TRY(text, readFileBounded(file, 64u << 20, "a viseme classifier"));
  std::istringstream in(text);
  std::string magic;
  int version = 0;
  std::size_t inputs = 0, hidden = 0, classes = 0, context = 0;
  in >> magic >> version >> inputs >> hidden >> classes >> context;
  FrameClassifier c;
  if (magic != kMagic || version != 1 || inputs != c.inputs_ || classes != kVisemeClasses || context != kContextFrames || hidden == 0 ||
      hidden > 4096)
    return errorAt(file.string(), "not a viseme classifier this program reads (expected '" + std::string(kMagic) + " 1 " +
                                      std::to_string(c.inputs_) + " H " + std::to_string(kVisemeClasses) + " " + std::to_string(kContextFrames) + "')");
  c.hidden_ = hidden;
  auto read = [&](std::vector<float>& into, std::size_t n) -> Status {
    into.resize(n);
    for (float& v : into) {
      std::string word;
      if (!(in >> word) || !parseNumber(word, v)) return errorAt(file.string(), "the weights end early or hold a non-number");
    }
    return success();
  };
  AVATARA_CHECK(read(c.w1_, hidden * inputs));
  AVATARA_CHECK(read(c.b1_, hidden));
  AVATARA_CHECK(read(c.w2_, classes * hidden));
  AVATARA_CHECK(read(c.b2_, classes));
  return c;
}

Status FrameClassifier::save(const std::filesystem::path& file) const {
  std::ostringstream out;
  out << kMagic << " 1 " << inputs_ << " " << hidden_ << " " << kVisemeClasses << " " << kContextFrames << "\n";
  out.precision(7);
  auto write = [&](const std::vector<float>& values, std::size_t perLine) {
    for (std::size_t i = 0; i < values.size(); ++i) out << values[i] << ((i + 1) % perLine == 0 ? '\n' : ' ');
    out << "\n";
  };
  write(w1_, inputs_);
  write(b1_, hidden_);
  write(w2_, hidden_);
  write(b2_, kVisemeClasses);
  return writeFileAtomically(file, out.str());
}

void FrameClassifier::input(const std::vector<FrameFeatures>& frames, std::size_t at, float* out) const {
  // The frame and its neighbours; past the recording's ends, its first and last frames.
  for (std::size_t k = 0; k < 2 * kContextFrames + 1; ++k) {
    const std::ptrdiff_t j = std::clamp<std::ptrdiff_t>(std::ptrdiff_t(at) + std::ptrdiff_t(k) - std::ptrdiff_t(kContextFrames), 0,
                                                        std::ptrdiff_t(frames.size()) - 1);
    std::copy(frames[std::size_t(j)].begin(), frames[std::size_t(j)].end(), out + k * kFrameFeatures);
  }
}

std::vector<std::array<float, kVisemeClasses>> FrameClassifier::logProbabilities(const std::vector<FrameFeatures>& frames) const {
  std::vector<std::array<float, kVisemeClasses>> out(frames.size());
  if (frames.empty()) return out;
  const Eigen::Map<const Matrix> w1(w1_.data(), Eigen::Index(hidden_), Eigen::Index(inputs_));
  const Eigen::Map<const Matrix> w2(w2_.data(), Eigen::Index(kVisemeClasses), Eigen::Index(hidden_));
  const Eigen::Map<const Vector> b1(b1_.data(), Eigen::Index(hidden_)), b2(b2_.data(), Eigen::Index(kVisemeClasses));
  // All frames at once: inputs as columns.
  Matrix x(static_cast<Eigen::Index>(inputs_), static_cast<Eigen::Index>(frames.size()));
  std::vector<float> column(inputs_);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    input(frames, f, column.data());
    x.col(Eigen::Index(f)) = Eigen::Map<const Vector>(column.data(), Eigen::Index(inputs_));
  }
  Matrix h = ((w1 * x).colwise() + b1).cwiseMax(0.0f);
  Matrix z = (w2 * h).colwise() + b2;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto col = z.col(Eigen::Index(f));
    const float top = col.maxCoeff();
    const float norm = top + std::log((col.array() - top).exp().sum());
    for (std::size_t c = 0; c < kVisemeClasses; ++c) out[f][c] = col(Eigen::Index(c)) - norm;
  }
  return out;
}

std::vector<int> decodeVisemes(const std::vector<std::array<float, kVisemeClasses>>& logp, float change, std::size_t minimum) {
  // States: (viseme, frames into it, capped at `minimum`); one may change viseme only from a
  // state that has lasted its minimum.
  const std::size_t n = logp.size(), m = std::max<std::size_t>(1, minimum), states = kVisemeClasses * m;
  if (n == 0) return {};
  constexpr float kNone = -std::numeric_limits<float>::infinity();
  std::vector<float> score(states, kNone), next(states);
  std::vector<std::uint16_t> back(n * states, 0);
  for (std::size_t v = 0; v < kVisemeClasses; ++v) score[v * m] = logp[0][v];
  for (std::size_t t = 1; t < n; ++t) {
    // The best and second-best finished states, to change from (not into the same viseme).
    std::size_t best = 0, second = 0;
    float bestScore = kNone, secondScore = kNone;
    for (std::size_t v = 0; v < kVisemeClasses; ++v) {
      const float s = score[v * m + m - 1];
      if (s > bestScore) secondScore = bestScore, second = best, bestScore = s, best = v;
      else if (s > secondScore) secondScore = s, second = v;
    }
    for (std::size_t v = 0; v < kVisemeClasses; ++v) {
      const float e = logp[t][v];
      // Into its first frame: from another viseme's finished state.
      const std::size_t from = best != v ? best : second;
      const float enter = (best != v ? bestScore : secondScore) + change;
      next[v * m] = enter + e;
      back[t * states + v * m] = std::uint16_t(from * m + m - 1);
      for (std::size_t d = 1; d < m; ++d) {
        float s = score[v * m + d - 1];
        std::size_t origin = v * m + d - 1;
        if (d == m - 1 && score[v * m + m - 1] > s) s = score[v * m + m - 1], origin = v * m + m - 1;  // staying on
        next[v * m + d] = s + e;
        back[t * states + v * m + d] = std::uint16_t(origin);
      }
    }
    score.swap(next);
  }
  std::size_t state = std::size_t(std::max_element(score.begin(), score.end()) - score.begin());
  std::vector<int> out(n);
  for (std::size_t t = n; t-- > 0;) {
    out[t] = int(state / m) + 1;
    if (t > 0) state = back[t * states + state];
  }
  return out;
}

std::vector<ClassifiedSegment> FrameClassifier::classify(std::span<const std::int16_t> samples) const {
  const std::vector<FrameFeatures> frames = frameFeatures(samples);
  const std::vector<int> visemes = decodeVisemes(logProbabilities(frames));
  std::vector<ClassifiedSegment> out;
  for (std::size_t f = 0; f < visemes.size(); ++f) {
    const double start = double(f) * kFrameSeconds;
    if (out.empty() || out.back().viseme != visemes[f]) out.push_back({visemes[f], start, start + kFrameSeconds});
    else out.back().end = start + kFrameSeconds;
  }
  return out;
}

double FrameClassifier::trainEpoch(const std::vector<std::vector<FrameFeatures>>& recordings, const std::vector<std::vector<int>>& labels,
                                   double rate, std::uint32_t seed) {
  std::vector<std::pair<std::size_t, std::size_t>> order;  // (recording, frame)
  for (std::size_t r = 0; r < recordings.size(); ++r)
    for (std::size_t f = 0; f < recordings[r].size(); ++f)
      if (labels[r][f] >= 1 && labels[r][f] <= int(kVisemeClasses)) order.push_back({r, f});
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  Eigen::Map<Matrix> w1(w1_.data(), Eigen::Index(hidden_), Eigen::Index(inputs_));
  Eigen::Map<Matrix> w2(w2_.data(), Eigen::Index(kVisemeClasses), Eigen::Index(hidden_));
  Eigen::Map<Vector> b1(b1_.data(), Eigen::Index(hidden_)), b2(b2_.data(), Eigen::Index(kVisemeClasses));
  constexpr std::size_t kBatch = 64;
  Matrix x(static_cast<Eigen::Index>(inputs_), static_cast<Eigen::Index>(kBatch));
  Matrix y = Matrix::Zero(static_cast<Eigen::Index>(kVisemeClasses), static_cast<Eigen::Index>(kBatch));
  std::vector<float> column(inputs_);
  double loss = 0;
  for (std::size_t at = 0; at < order.size(); at += kBatch) {
    const std::size_t n = std::min(kBatch, order.size() - at);
    y.setZero();
    for (std::size_t i = 0; i < n; ++i) {
      const auto [r, f] = order[at + i];
      input(recordings[r], f, column.data());
      x.col(Eigen::Index(i)) = Eigen::Map<const Vector>(column.data(), Eigen::Index(inputs_));
      y(labels[r][f] - 1, Eigen::Index(i)) = 1.0f;
    }
    const auto xs = x.leftCols(Eigen::Index(n));
    Matrix pre = (w1 * xs).colwise() + b1;
    Matrix h = pre.cwiseMax(0.0f);
    Matrix z = (w2 * h).colwise() + b2;
    for (Eigen::Index i = 0; i < Eigen::Index(n); ++i) {
      const float top = z.col(i).maxCoeff();
      z.col(i) = (z.col(i).array() - top).exp();
      z.col(i) /= z.col(i).sum();
      loss -= std::log(std::max(1e-9f, (z.col(i).array() * y.col(i).array()).sum()));
    }
    // Softmax with cross-entropy: the output's error is p - y.
    const Matrix dz = (z - y.leftCols(Eigen::Index(n))) / float(n);
    const Matrix dh = (w2.transpose() * dz).cwiseProduct((pre.array() > 0.0f).cast<float>().matrix());
    w2 -= float(rate) * dz * h.transpose();
    b2 -= float(rate) * dz.rowwise().sum();
    w1 -= float(rate) * dh * xs.transpose();
    b1 -= float(rate) * dh.rowwise().sum();
  }
  return order.empty() ? 0.0 : loss / double(order.size());
}

}  // namespace avatara::speech
