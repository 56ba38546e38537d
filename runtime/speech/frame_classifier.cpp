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
#include "runtime/speech/script_decoder.h"
#include "runtime/core/number.h"

namespace avatara::speech {

namespace {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXf;

constexpr const char* kMagic = "avatara-viseme-classifier";

}  // namespace

FrameClassifier FrameClassifier::untrained(const std::vector<std::size_t>& hidden, std::uint32_t seed, const FeaturePrior& prior,
                                           std::size_t context) {
  FrameClassifier c;
  c.prior_ = prior;
  c.context_ = context;
  c.inputs_ = (2 * context + 1) * kFrameFeatures;
  std::mt19937 random(seed);
  std::size_t in = c.inputs_;
  std::vector<std::size_t> sizes = hidden;
  sizes.push_back(kVisemeClasses);
  for (std::size_t out : sizes) {
    // He initialisation, for ReLU.
    std::normal_distribution<float> draw(0.0f, std::sqrt(2.0f / float(in)));
    Layer l{in, out, std::vector<float>(in * out), std::vector<float>(out, 0.0f)};
    for (float& w : l.w) w = draw(random);
    c.layers_.push_back(std::move(l));
    in = out;
  }
  return c;
}

std::vector<std::size_t> FrameClassifier::hidden() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i + 1 < layers_.size(); ++i) out.push_back(layers_[i].out);
  return out;
}

Result<FrameClassifier> FrameClassifier::load(const std::filesystem::path& file) {
  AVATARA_TRY(text, readFileBounded(file, 64u << 20, "a viseme classifier"));
  std::istringstream in(text);
  std::string magic;
  int version = 0;
  std::size_t inputs = 0, classes = 0, context = 0, depth = 0;
  in >> magic >> version;
  if (magic == kMagic && version == 1)
    return errorAt(file.string(), "a viseme classifier of an earlier version, before the features were normalised as they are heard; "
                                  "retrain it (make train)");
  in >> inputs >> classes >> context >> depth;
  const std::string expected = "(expected '" + std::string(kMagic) + " 2 INPUTS " + std::to_string(kVisemeClasses) +
                               " CONTEXT LAYERS H1 H2...', INPUTS = (2 CONTEXT + 1) " + std::to_string(kFrameFeatures) + ")";
  if (magic != kMagic || version != 2 || context > kMaxContextFrames || inputs != (2 * context + 1) * kFrameFeatures ||
      classes != kVisemeClasses || depth == 0 || depth > 8)
    return errorAt(file.string(), "not a viseme classifier this program reads " + expected);
  std::vector<std::size_t> hidden(depth);
  for (std::size_t& h : hidden)
    if (!(in >> h) || h == 0 || h > 4096) return errorAt(file.string(), "a layer's size is not 1..4096 " + expected);
  FrameClassifier c = untrained(hidden, 0, FeaturePrior::neutral(), context);
  auto read = [&](std::vector<float>& into, std::size_t n) -> Status {
    into.resize(n);
    for (float& v : into) {
      std::string word;
      if (!(in >> word) || !parseNumber(word, v)) return errorAt(file.string(), "the weights end early or hold a non-number");
    }
    return success();
  };
  std::vector<float> mean, deviation;
  AVATARA_CHECK(read(mean, kFrameFeatures));
  AVATARA_CHECK(read(deviation, kFrameFeatures));
  for (std::size_t d = 0; d < kFrameFeatures; ++d) {
    if (!(deviation[d] > 0.0f)) return errorAt(file.string(), "a feature's deviation is not positive");
    c.prior_.mean[d] = mean[d], c.prior_.deviation[d] = deviation[d];
  }
  for (Layer& l : c.layers_) {
    AVATARA_CHECK(read(l.w, l.in * l.out));
    AVATARA_CHECK(read(l.b, l.out));
  }
  // After the weights, optionally the decoder's prior for closed lips.
  if (std::string word; in >> word) {
    std::string value;
    if (word != "closure-bias" || !(in >> value) || !parseNumber(value, c.closureBias_) || !(std::abs(c.closureBias_) <= 10.0f))
      return errorAt(file.string(), "after the weights, expected 'closure-bias X' (a log-probability bonus, -10..10), found '" + word + "'");
    if (in >> word) return errorAt(file.string(), "'" + word + "' after closure-bias: the file should end there");
  }
  return c;
}

Status FrameClassifier::save(const std::filesystem::path& file) const {
  std::ostringstream out;
  out << kMagic << " 2 " << inputs_ << " " << kVisemeClasses << " " << context_ << " " << layers_.size() - 1;
  for (std::size_t h : hidden()) out << " " << h;
  out << "\n";
  out.precision(7);
  auto write = [&](const std::vector<float>& values, std::size_t perLine) {
    for (std::size_t i = 0; i < values.size(); ++i) out << values[i] << ((i + 1) % perLine == 0 ? '\n' : ' ');
    out << "\n";
  };
  write(std::vector<float>(prior_.mean.begin(), prior_.mean.end()), kFrameFeatures);
  write(std::vector<float>(prior_.deviation.begin(), prior_.deviation.end()), kFrameFeatures);
  for (const Layer& l : layers_) {
    write(l.w, l.in);
    write(l.b, l.out);
  }
  if (closureBias_ != 0.0f) out << "closure-bias " << closureBias_ << "\n";
  return writeFileAtomically(file, out.str());
}

void FrameClassifier::input(const std::vector<FrameFeatures>& frames, std::size_t at, float* out) const {
  // The frame and its neighbours; past the recording's ends, its first and last frames.
  for (std::size_t k = 0; k < 2 * context_ + 1; ++k) {
    const std::ptrdiff_t j = std::clamp<std::ptrdiff_t>(std::ptrdiff_t(at) + std::ptrdiff_t(k) - std::ptrdiff_t(context_), 0,
                                                        std::ptrdiff_t(frames.size()) - 1);
    std::copy(frames[std::size_t(j)].begin(), frames[std::size_t(j)].end(), out + k * kFrameFeatures);
  }
}

namespace {

// Softmax's log of each column, appended to `out`.
void logSoftmaxColumns(const Matrix& z, std::vector<VisemeLogProbabilities>& out) {
  for (Eigen::Index f = 0; f < z.cols(); ++f) {
    const auto col = z.col(f);
    const float top = col.maxCoeff();
    const float norm = top + std::log((col.array() - top).exp().sum());
    VisemeLogProbabilities p;
    for (std::size_t c = 0; c < kVisemeClasses; ++c) p[c] = col(Eigen::Index(c)) - norm;
    out.push_back(p);
  }
}

}  // namespace

struct FrameClassifier::Math {
  // The network on frames as columns: the output layer's activations.
  static Matrix forward(const std::vector<Layer>& layers, const Matrix& x) {
    Matrix a = x;
    for (std::size_t i = 0; i < layers.size(); ++i) {
      const Layer& l = layers[i];
      const Eigen::Map<const Matrix> w(l.w.data(), Eigen::Index(l.out), Eigen::Index(l.in));
      const Eigen::Map<const Vector> b(l.b.data(), Eigen::Index(l.out));
      Matrix z = (w * a).colwise() + b;
      a = i + 1 < layers.size() ? Matrix(z.cwiseMax(0.0f)) : std::move(z);
    }
    return a;
  }
};

std::vector<VisemeLogProbabilities> FrameClassifier::logProbabilities(const std::vector<FrameFeatures>& frames) const {
  std::vector<VisemeLogProbabilities> out;
  if (frames.empty()) return out;
  out.reserve(frames.size());
  // All frames at once: inputs as columns.
  Matrix x(static_cast<Eigen::Index>(inputs_), static_cast<Eigen::Index>(frames.size()));
  std::vector<float> column(inputs_);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    input(frames, f, column.data());
    x.col(Eigen::Index(f)) = Eigen::Map<const Vector>(column.data(), Eigen::Index(inputs_));
  }
  logSoftmaxColumns(Math::forward(layers_, x), out);
  return out;
}

void FrameClassifier::logProbabilities(const std::deque<FrameFeatures>& in, std::size_t base, std::size_t first, std::size_t count,
                                       std::size_t last, std::vector<VisemeLogProbabilities>& out) const {
  if (count == 0) return;
  Matrix x(static_cast<Eigen::Index>(inputs_), static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = 0; k < 2 * context_ + 1; ++k) {
      // The frame and its neighbours; past the recording's ends, its first and last frames.
      const std::ptrdiff_t j = std::clamp<std::ptrdiff_t>(std::ptrdiff_t(first + i + k) - std::ptrdiff_t(context_), 0, std::ptrdiff_t(last));
      const FrameFeatures& f = in[std::size_t(std::max<std::ptrdiff_t>(j, std::ptrdiff_t(base))) - base];
      for (std::size_t d = 0; d < kFrameFeatures; ++d) x(Eigen::Index(k * kFrameFeatures + d), Eigen::Index(i)) = f[d];
    }
  logSoftmaxColumns(Math::forward(layers_, x), out);
}

VisemeDecoder::VisemeDecoder(std::size_t lag, float change, std::size_t minimum, float closureBias)
    : lag_(lag), m_(std::max<std::size_t>(1, minimum)), change_(change), closureBias_(closureBias), score_(kVisemeClasses * m_),
      next_(kVisemeClasses * m_) {}

// States: (viseme, frames into it, capped at the minimum); one may change viseme only from a
// state that has lasted its minimum.
void VisemeDecoder::push(const VisemeLogProbabilities& logp, std::vector<int>& decided) {
  constexpr float kNone = -std::numeric_limits<float>::infinity();
  const std::size_t m = m_, states = kVisemeClasses * m;
  if (frames_ == 0) {
    std::fill(score_.begin(), score_.end(), kNone);
    for (std::size_t v = 0; v < kVisemeClasses; ++v) score_[v * m] = logp[v] + (v == 0 ? closureBias_ : 0.0f);
  } else {
    std::vector<std::uint16_t> back(states);
    // The best and second-best finished states, to change from (not into the same viseme).
    std::size_t best = 0, second = 0;
    float bestScore = kNone, secondScore = kNone;
    for (std::size_t v = 0; v < kVisemeClasses; ++v) {
      const float s = score_[v * m + m - 1];
      if (s > bestScore) secondScore = bestScore, second = best, bestScore = s, best = v;
      else if (s > secondScore) secondScore = s, second = v;
    }
    for (std::size_t v = 0; v < kVisemeClasses; ++v) {
      const float e = logp[v] + (v == 0 ? closureBias_ : 0.0f);
      // Into its first frame: from another viseme's finished state.
      const std::size_t from = best != v ? best : second;
      next_[v * m] = (best != v ? bestScore : secondScore) + change_ + e;
      back[v * m] = std::uint16_t(from * m + m - 1);
      for (std::size_t d = 1; d < m; ++d) {
        float s = score_[v * m + d - 1];
        std::size_t origin = v * m + d - 1;
        if (d == m - 1 && score_[v * m + m - 1] > s) s = score_[v * m + m - 1], origin = v * m + m - 1;  // staying on
        next_[v * m + d] = s + e;
        back[v * m + d] = std::uint16_t(origin);
      }
    }
    score_.swap(next_);
    back_.push_back(std::move(back));
  }
  ++frames_;
  if (lag_ != kWholeRecording && frames_ > lag_) {
    trace(frames_ - lag_, decided);
    while (back_.size() > lag_) back_.pop_front();
  }
}

void VisemeDecoder::finish(std::vector<int>& decided) {
  trace(frames_, decided);
  back_.clear();
}

// Decides frames [decided_, to) from the best state now, traced back.
void VisemeDecoder::trace(std::size_t to, std::vector<int>& decided) {
  if (to <= decided_ || frames_ == 0) return;
  std::size_t state = std::size_t(std::max_element(score_.begin(), score_.end()) - score_.begin());
  const std::size_t base = frames_ - back_.size();  // the frame of back_.front()
  std::vector<int> path(to - decided_);
  for (std::size_t k = frames_ - 1;; --k) {
    if (k < to) path[k - decided_] = int(state / m_) + 1;
    if (k == decided_) break;
    state = back_[k - base][state];
  }
  decided.insert(decided.end(), path.begin(), path.end());
  decided_ = to;
}

std::vector<int> decodeVisemes(const std::vector<VisemeLogProbabilities>& logp, float change, std::size_t minimum) {
  VisemeDecoder decoder(kWholeRecording, change, minimum);
  std::vector<int> out;
  out.reserve(logp.size());
  for (const auto& p : logp) decoder.push(p, out);
  decoder.finish(out);
  return out;
}

LiveVisemes::LiveVisemes(const FrameClassifier& classifier, std::size_t lag)
    : classifier_(classifier), features_(classifier.prior()),
      decoder_(lag, kVisemeChangeCost, kMinimumVisemeFrames, classifier.closureBias()) {}

LiveVisemes::LiveVisemes(const FrameClassifier& classifier, std::vector<ScriptedViseme> script, std::size_t lag)
    : classifier_(classifier), features_(classifier.prior()), decoder_(lag),
      script_(std::make_unique<ScriptDecoder>(std::move(script), lag)) {}

LiveVisemes::~LiveVisemes() = default;

void LiveVisemes::push(std::span<const std::int16_t> samples) {
  samples_ += samples.size();
  fresh_.clear();
  features_.push(samples, fresh_);
  window_.insert(window_.end(), fresh_.begin(), fresh_.end());
  score(false);
}

void LiveVisemes::finish() {
  score(true);
  decided_.clear();
  if (script_) script_->finish(decided_);
  else decoder_.finish(decided_);
  append(decided_);
}

// Every frame whose context has arrived (all of them at the end) through the network and the decoder.
void LiveVisemes::score(bool final) {
  const std::size_t have = windowBase_ + window_.size();
  if (have == 0) return;
  const std::size_t context = classifier_.context();
  const std::size_t ready = final ? have : (have > context ? have - context : 0);
  if (ready <= scored_) return;
  logp_.clear();
  classifier_.logProbabilities(window_, windowBase_, scored_, ready - scored_, have - 1, logp_);
  decided_.clear();
  for (const auto& p : logp_) script_ ? script_->push(p, decided_) : decoder_.push(p, decided_);
  scored_ = ready;
  append(decided_);
  // Keep only the context the next frames need.
  while (windowBase_ + context < scored_ && !window_.empty()) window_.pop_front(), ++windowBase_;
}

void LiveVisemes::append(const std::vector<int>& visemes) {
  for (int v : visemes) {
    const double start = double(decidedFrames_++) * kFrameSeconds;
    if (segments_.empty() || segments_.back().viseme != v) segments_.push_back({v, start, start + kFrameSeconds});
    else segments_.back().end = start + kFrameSeconds;
  }
}

std::vector<ClassifiedSegment> FrameClassifier::classify(std::span<const std::int16_t> samples) const {
  LiveVisemes whole(*this, kWholeRecording);
  whole.push(samples);
  whole.finish();
  return whole.segments();
}

double FrameClassifier::trainEpoch(const std::vector<std::vector<FrameFeatures>>& recordings, const std::vector<std::vector<int>>& labels,
                                   double rate, std::uint32_t seed, const std::array<float, kVisemeClasses>& weights) {
  std::vector<std::pair<std::size_t, std::size_t>> order;  // (recording, frame)
  for (std::size_t r = 0; r < recordings.size(); ++r)
    for (std::size_t f = 0; f < recordings[r].size(); ++f)
      if (labels[r][f] >= 1 && labels[r][f] <= int(kVisemeClasses)) order.push_back({r, f});
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  constexpr std::size_t kBatch = 64;
  Matrix x(static_cast<Eigen::Index>(inputs_), static_cast<Eigen::Index>(kBatch));
  Matrix y = Matrix::Zero(static_cast<Eigen::Index>(kVisemeClasses), static_cast<Eigen::Index>(kBatch));
  Vector weight(static_cast<Eigen::Index>(kBatch));
  std::vector<float> column(inputs_);
  std::vector<Matrix> activations(layers_.size() + 1);  // the input, then each layer's output
  double loss = 0;
  for (std::size_t at = 0; at < order.size(); at += kBatch) {
    const std::size_t n = std::min(kBatch, order.size() - at);
    y.setZero();
    for (std::size_t i = 0; i < n; ++i) {
      const auto [r, f] = order[at + i];
      input(recordings[r], f, column.data());
      x.col(Eigen::Index(i)) = Eigen::Map<const Vector>(column.data(), Eigen::Index(inputs_));
      y(labels[r][f] - 1, Eigen::Index(i)) = 1.0f;
      weight(Eigen::Index(i)) = weights[std::size_t(labels[r][f] - 1)];
    }
    activations[0] = x.leftCols(Eigen::Index(n));
    for (std::size_t k = 0; k < layers_.size(); ++k) {
      const Layer& l = layers_[k];
      const Eigen::Map<const Matrix> w(l.w.data(), Eigen::Index(l.out), Eigen::Index(l.in));
      const Eigen::Map<const Vector> b(l.b.data(), Eigen::Index(l.out));
      Matrix z = (w * activations[k]).colwise() + b;
      activations[k + 1] = k + 1 < layers_.size() ? Matrix(z.cwiseMax(0.0f)) : std::move(z);
    }
    Matrix& z = activations.back();
    for (Eigen::Index i = 0; i < Eigen::Index(n); ++i) {
      const float top = z.col(i).maxCoeff();
      z.col(i) = (z.col(i).array() - top).exp();
      z.col(i) /= z.col(i).sum();
      loss -= std::log(std::max(1e-9f, (z.col(i).array() * y.col(i).array()).sum()));
    }
    // Softmax with cross-entropy: the output's error is p - y (weighted by the frame's viseme);
    // back through the layers, ReLU passing the error where its input was positive.
    Matrix delta = (z - y.leftCols(Eigen::Index(n))) * weight.head(Eigen::Index(n)).asDiagonal() / float(n);
    for (std::size_t k = layers_.size(); k-- > 0;) {
      Layer& l = layers_[k];
      Eigen::Map<Matrix> w(l.w.data(), Eigen::Index(l.out), Eigen::Index(l.in));
      Eigen::Map<Vector> b(l.b.data(), Eigen::Index(l.out));
      Matrix below;
      if (k > 0) below = (w.transpose() * delta).cwiseProduct((activations[k].array() > 0.0f).cast<float>().matrix());
      w -= float(rate) * delta * activations[k].transpose();
      b -= float(rate) * delta.rowwise().sum();
      if (k > 0) delta = std::move(below);
    }
  }
  return order.empty() ? 0.0 : loss / double(order.size());
}

}  // namespace avatara::speech
