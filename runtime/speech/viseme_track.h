// Lip-sync (paper 4.5, and Cohen–Massaro beyond it): phoneme events of a synthesis become
// viseme segments; segments too short to be seen at the frame rate are absorbed by a neighbour
// — except the closures that must be seen (b p m, f v), which are stretched to one frame — and
// at any time t the visemes blend by dominance functions D(t) = α·exp(−θ·|t − centre|^c), with
// separate rates before and after a segment's centre, normalised: F(t) = Σ D_s·T_s / Σ D_s.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/speech/phoneme_map.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::speech {

struct VisemeSegment {
  int viseme = kNeutralViseme;
  double start = 0.0, end = 0.0;  // seconds
  std::string phonemes;           // the phonemes it shows, space-separated
};

struct LipSyncOptions {
  double framesPerSecond = 30.0;
  double closureDominance = 8.0;  // α for b p m and f v: the lips must meet
  double vowelDominance = 1.0;    // α for the rest
  double reachBefore = 0.35;      // dominance at a segment's start, relative to its centre
  double reachAfter = 0.25;       // and at its end (anticipation is stronger than carry-over)
  double exponent = 1.0;          // c
};

struct VisemeTrack {
  std::vector<VisemeSegment> segments;
  double duration = 0.0;
  std::vector<std::string> unmapped;  // phonemes the map did not know (shown as neutral)
  LipSyncOptions options;

  // The normalised blend weights of the visemes at time t (seconds), strongest first.
  std::vector<std::pair<int, float>> weightsAt(double t) const;
  // The same weights by viseme id (index 0 unused), for a player's frame: no allocation.
  using VisemeWeights = std::array<float, kNeutralViseme + 1>;
  void weightsAt(double t, VisemeWeights& weights) const;
  // The segment covering t, or null.
  const VisemeSegment* segmentAt(double t) const;
};

struct PhonemeTiming {
  std::string name;
  double start = 0.0;  // seconds; each lasts until the next one starts
};

VisemeTrack lipSync(const std::vector<PhonemeTiming>& phonemes, double duration, const PhonemeMap& map,
                    const LipSyncOptions& options = {});
VisemeTrack lipSync(const Speech& speech, const PhonemeMap& map, const LipSyncOptions& options = {});

// A track from segments already made (read back from a schedule), for blending.
VisemeTrack trackOf(std::vector<VisemeSegment> segments, double duration, const LipSyncOptions& options = {});

}  // namespace avatara::speech
