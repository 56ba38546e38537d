#include "runtime/speech/viseme_track.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace avatara::speech {

namespace {

bool mustBeSeen(int viseme) { return viseme == 1 || viseme == 2; }

}  // namespace

VisemeTrack lipSync(const Speech& speech, const PhonemeMap& map, const LipSyncOptions& options) {
  std::vector<PhonemeTiming> phonemes;
  for (const SpeechEvent& e : speech.events)
    if (e.kind == SpeechEventKind::Phoneme) phonemes.push_back({e.name, speech.seconds(e.sample)});
  return lipSync(phonemes, speech.duration(), map, options);
}

VisemeTrack trackOf(std::vector<VisemeSegment> segments, double duration, const LipSyncOptions& options) {
  VisemeTrack track;
  std::stable_sort(segments.begin(), segments.end(), [](auto& a, auto& b) { return a.start < b.start; });
  track.segments = std::move(segments);
  track.duration = duration;
  track.options = options;
  return track;
}

VisemeTrack lipSync(const std::vector<PhonemeTiming>& unsorted, double duration, const PhonemeMap& map,
                    const LipSyncOptions& options) {
  VisemeTrack track;
  track.options = options;
  track.duration = duration;
  std::vector<PhonemeTiming> phonemes = unsorted;
  std::stable_sort(phonemes.begin(), phonemes.end(), [](auto& a, auto& b) { return a.start < b.start; });
  for (std::size_t i = 0; i < phonemes.size(); ++i) {
    const double start = phonemes[i].start;
    const double end = i + 1 < phonemes.size() ? phonemes[i + 1].start : track.duration;
    if (end <= start) continue;
    int viseme = kNeutralViseme;
    if (auto v = map.visemeOf(phonemes[i].name)) viseme = *v;
    else if (std::find(track.unmapped.begin(), track.unmapped.end(), phonemes[i].name) == track.unmapped.end())
      track.unmapped.push_back(phonemes[i].name);
    if (!track.segments.empty() && track.segments.back().viseme == viseme && track.segments.back().end >= start - 1e-9) {
      track.segments.back().end = end;
      track.segments.back().phonemes += " " + phonemes[i].name;
    } else {
      track.segments.push_back({viseme, start, end, phonemes[i].name});
    }
  }

  // Too short to be seen: closures stretch to a frame, the rest join a neighbour.
  const double frame = 1.0 / options.framesPerSecond;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < track.segments.size(); ++i) {
      VisemeSegment& s = track.segments[i];
      const double length = s.end - s.start;
      if (length >= frame - 1e-9) continue;
      if (mustBeSeen(s.viseme)) {
        // Take the missing time from both sides (from neighbours that can spare it).
        const double need = frame - length;
        const double before = i > 0 ? std::min(need / 2, std::max(0.0, (track.segments[i - 1].end - track.segments[i - 1].start) - frame)) : 0.0;
        const double after = i + 1 < track.segments.size()
                                 ? std::min(need - before, std::max(0.0, (track.segments[i + 1].end - track.segments[i + 1].start) - frame))
                                 : 0.0;
        if (before <= 0.0 && after <= 0.0) continue;  // nothing to spare: leave it
        s.start -= before;
        s.end += after;
        if (i > 0) track.segments[i - 1].end = s.start;
        if (i + 1 < track.segments.size()) track.segments[i + 1].start = s.end;
        changed = true;
        continue;
      }
      // Absorbed by the longer neighbour.
      const bool hasBefore = i > 0, hasAfter = i + 1 < track.segments.size();
      if (!hasBefore && !hasAfter) continue;
      const bool intoBefore =
          hasBefore && (!hasAfter || (track.segments[i - 1].end - track.segments[i - 1].start) >=
                                          (track.segments[i + 1].end - track.segments[i + 1].start));
      if (intoBefore) {
        track.segments[i - 1].end = s.end;
        track.segments[i - 1].phonemes += " " + s.phonemes;
      } else {
        track.segments[i + 1].start = s.start;
        track.segments[i + 1].phonemes = s.phonemes + " " + track.segments[i + 1].phonemes;
      }
      track.segments.erase(track.segments.begin() + std::ptrdiff_t(i));
      changed = true;
      break;
    }
  }
  // Neighbours that became the same viseme merge.
  for (std::size_t i = 1; i < track.segments.size();) {
    if (track.segments[i].viseme == track.segments[i - 1].viseme) {
      track.segments[i - 1].end = track.segments[i].end;
      track.segments[i - 1].phonemes += " " + track.segments[i].phonemes;
      track.segments.erase(track.segments.begin() + std::ptrdiff_t(i));
    } else {
      ++i;
    }
  }
  return track;
}

void VisemeTrack::weightsAt(double t, VisemeWeights& weights) const {
  weights.fill(0.0f);
  std::array<double, kNeutralViseme + 1> dominance{};
  double total = 0.0;
  // Segments are in time order and dominance beyond 0.4 s is negligible: visit only the few
  // around t, so a frame costs the same at any point of a long performance.
  constexpr double kReach = 0.4;
  auto first = std::lower_bound(segments.begin(), segments.end(), t - kReach,
                                [](const VisemeSegment& s, double time) { return s.end < time; });
  for (auto it = first; it != segments.end() && it->start <= t + kReach; ++it) {
    const VisemeSegment& s = *it;
    if (s.viseme < 1 || s.viseme > kNeutralViseme) continue;
    const double half = std::max(0.5 * (s.end - s.start), 1e-3);
    const double centre = 0.5 * (s.start + s.end);
    const double tau = t - centre;
    // θ such that the dominance has fallen to `reach` at the segment's edge.
    const double reach = tau < 0.0 ? options.reachBefore : options.reachAfter;
    const double theta = -std::log(reach) / std::pow(half, options.exponent);
    const double alpha = mustBeSeen(s.viseme) ? options.closureDominance : options.vowelDominance;
    const double d = alpha * std::exp(-theta * std::pow(std::abs(tau), options.exponent));
    dominance[std::size_t(s.viseme)] += d;
    total += d;
  }
  if (total <= 0.0) {
    weights[kNeutralViseme] = 1.0f;
    return;
  }
  for (std::size_t v = 1; v < dominance.size(); ++v)
    if (dominance[v] / total > 1e-3) weights[v] = float(dominance[v] / total);
}

std::vector<std::pair<int, float>> VisemeTrack::weightsAt(double t) const {
  VisemeWeights weights;
  weightsAt(t, weights);
  std::vector<std::pair<int, float>> out;
  for (std::size_t v = 1; v < weights.size(); ++v)
    if (weights[v] > 0.0f) out.emplace_back(int(v), weights[v]);
  std::stable_sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.second > b.second; });
  return out;
}

const VisemeSegment* VisemeTrack::segmentAt(double t) const {
  auto it = std::upper_bound(segments.begin(), segments.end(), t, [](double time, const VisemeSegment& s) { return time < s.end; });
  return it != segments.end() && t >= it->start ? &*it : nullptr;
}

}  // namespace avatara::speech
