// Recorded speech without a transcript, the paper's way (4.5): "speech is first segmented into
// frames. For each frame most probable viseme is determined." Each 10 ms frame's features
// (frame_features.h), with the frames either side (eight by default), go through a small neural
// network (ReLU hidden layers, plain C++ on Eigen) that gives the probability of each of the 20
// visemes; a Viterbi pass over those with a cost for changing viseme, a minimum of 30 ms in each
// and the model's prior for closed lips then chooses the sequence, so the mouth does not chatter.
// The network is trained on speech espeak-ng synthesises with its own phoneme times and on real
// recorded prompts aligned with their transcripts (avatara-train-visemes, `make train`).
//
// Live: LiveVisemes takes sound in chunks as it arrives and decides each frame's viseme a fixed
// lag behind it (the features' 25 ms window, the network's 80 ms of context and kLiveLagFrames of
// Viterbi look-ahead: about 165 ms); a whole recording is the same pass with the decision left to the end.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/speech/frame_features.h"

namespace avatara::speech {

inline constexpr std::size_t kContextFrames = 8;  // each side, by default (a model says its own)
inline constexpr std::size_t kMaxContextFrames = 32;
inline constexpr std::size_t kVisemeClasses = 20;
// Frames a live decision waits for later frames to confirm it.
inline constexpr std::size_t kLiveLagFrames = 6;
inline constexpr std::size_t kWholeRecording = std::numeric_limits<std::size_t>::max();
using VisemeLogProbabilities = std::array<float, kVisemeClasses>;

struct ClassifiedSegment {
  int viseme = 20;
  double start = 0, end = 0;
};

class FrameClassifier {
 public:
  // A network with hidden layers of `hidden` units each, weights drawn from `seed`; its
  // features normalised from `prior`.
  static FrameClassifier untrained(const std::vector<std::size_t>& hidden, std::uint32_t seed,
                                   const FeaturePrior& prior = FeaturePrior::neutral(), std::size_t context = kContextFrames);
  static Result<FrameClassifier> load(const std::filesystem::path& file);
  Status save(const std::filesystem::path& file) const;

  // Per frame, the log probability of each viseme (index v - 1).
  std::vector<VisemeLogProbabilities> logProbabilities(const std::vector<FrameFeatures>& frames) const;
  // The frames in[first, first + count) with their context (`in` holds frames from index
  // `base`; `last` is the last frame there will be, for the context past it).
  void logProbabilities(const std::deque<FrameFeatures>& in, std::size_t base, std::size_t first, std::size_t count,
                        std::size_t last, std::vector<VisemeLogProbabilities>& out) const;
  // The visemes of a recording (16 kHz mono), decoded with the minimum duration and the cost of
  // a change.
  std::vector<ClassifiedSegment> classify(std::span<const std::int16_t> samples) const;
  // The features this classifier hears: normalised from its prior.
  std::vector<FrameFeatures> features(std::span<const std::int16_t> samples) const { return frameFeatures(samples, prior_); }
  const FeaturePrior& prior() const { return prior_; }
  // What the decoder adds to the closed lips' log probability in every frame (0 for none). A
  // frame classifier trained frame by frame spreads a b, p or m's few closed frames over its
  // neighbours (d t n, f v, rest) in a voice it never heard; a viewer sees a missed closure
  // where a brief one on a t or an s goes by, so a model may carry this prior with it
  // (`closure-bias` after its weights; avatara-train-visemes --closure-bias).
  float closureBias() const { return closureBias_; }
  void setClosureBias(float bias) { closureBias_ = bias; }

  // One pass of minibatch gradient descent over frames and their visemes (1..20); returns the
  // mean cross-entropy.
  // `weights`: each viseme's weight in the loss (rare visemes — a closure is a few frames —
  // count more, so the network does not learn to skip them).
  double trainEpoch(const std::vector<std::vector<FrameFeatures>>& recordings, const std::vector<std::vector<int>>& labels,
                    double rate, std::uint32_t seed, const std::array<float, kVisemeClasses>& weights = uniformWeights());
  static std::array<float, kVisemeClasses> uniformWeights() {
    std::array<float, kVisemeClasses> w;
    w.fill(1.0f);
    return w;
  }

  std::size_t inputs() const { return inputs_; }
  std::size_t context() const { return context_; }  // frames each side a frame is heard with
  std::vector<std::size_t> hidden() const;

 private:
  FrameClassifier() = default;
  void input(const std::vector<FrameFeatures>& frames, std::size_t at, float* out) const;
  std::size_t context_ = kContextFrames, inputs_ = (2 * kContextFrames + 1) * kFrameFeatures;
  FeaturePrior prior_ = FeaturePrior::neutral();
  float closureBias_ = 0.0f;
  struct Layer {
    std::size_t in = 0, out = 0;
    std::vector<float> w, b;  // out × in (row-major), out
  };
  std::vector<Layer> layers_;  // the hidden layers (ReLU), then the output (softmax)
  struct Math;  // the network's arithmetic (Eigen, in the source file)
};

inline constexpr float kVisemeChangeCost = -4.0f;  // log 0.018
inline constexpr std::size_t kMinimumVisemeFrames = 3;

// Viterbi over the visemes as frames arrive: a change of viseme costs `change` (log), each lasts
// at least `minimum` frames, and the closed lips (viseme 1) gain `closureBias` (log) a frame. A
// frame is decided once `lag` more have come (the best path's frame then); with
// kWholeRecording, only at finish — the most probable sequence.
class VisemeDecoder {
 public:
  explicit VisemeDecoder(std::size_t lag = kWholeRecording, float change = kVisemeChangeCost, std::size_t minimum = kMinimumVisemeFrames,
                         float closureBias = 0.0f);
  // Appends the visemes (1..20) of the frames now decided, in order.
  void push(const VisemeLogProbabilities& logp, std::vector<int>& decided);
  void finish(std::vector<int>& decided);

 private:
  void trace(std::size_t to, std::vector<int>& decided);
  std::size_t lag_, m_;
  float change_, closureBias_;
  std::vector<float> score_, next_;
  std::deque<std::vector<std::uint16_t>> back_;  // the last frames' best predecessors
  std::size_t frames_ = 0, decided_ = 0;
};

// The most probable viseme sequence of a recording's frames.
std::vector<int> decodeVisemes(const std::vector<VisemeLogProbabilities>& logProbabilities, float change = kVisemeChangeCost,
                               std::size_t minimum = kMinimumVisemeFrames);

class ScriptDecoder;
struct ScriptedViseme;

// A recording or a live feed lip-synced as it is heard (16 kHz mono, chunks of any size): the
// segments decided so far grow with each push; finish() decides the rest. With a script (the
// transcript's visemes, script_decoder.h) it follows the script rather than choosing freely.
class LiveVisemes {
 public:
  explicit LiveVisemes(const FrameClassifier& classifier, std::size_t lag = kLiveLagFrames);
  LiveVisemes(const FrameClassifier& classifier, std::vector<ScriptedViseme> script, std::size_t lag = kLiveLagFrames);
  ~LiveVisemes();
  void push(std::span<const std::int16_t> samples);
  void finish();
  const std::vector<ClassifiedSegment>& segments() const { return segments_; }
  double heardSeconds() const { return double(samples_) / kFeatureRate; }
  double decidedSeconds() const { return double(decidedFrames_) * kFrameSeconds; }

 private:
  void score(bool final);
  void append(const std::vector<int>& visemes);
  const FrameClassifier& classifier_;
  FeatureStream features_;
  VisemeDecoder decoder_;
  std::unique_ptr<ScriptDecoder> script_;  // in place of decoder_ when there is one
  std::deque<FrameFeatures> window_;  // frames from windowBase_ on
  std::size_t windowBase_ = 0, scored_ = 0, samples_ = 0, decidedFrames_ = 0;
  std::vector<FrameFeatures> fresh_;
  std::vector<VisemeLogProbabilities> logp_;
  std::vector<int> decided_;
  std::vector<ClassifiedSegment> segments_;
};

}  // namespace avatara::speech
