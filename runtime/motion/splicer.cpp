#include "runtime/motion/splicer.h"

#include "runtime/core/limits.h"

#include <algorithm>
#include <cmath>

#include "runtime/motion/splice_detail.h"
#include "runtime/motion/splice_timeline.h"

namespace avatara::motion {

namespace {

using namespace detail;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

using Candidates = std::vector<std::vector<const UnitData*>>;

// Per request, the units performing its function, nearest in intensity first (eight at most).
Result<Candidates> gatherCandidates(const UnitLibrary& library, UnitCache& cache, std::span<const GestureRequest> requests) {
  Candidates candidates;
  for (const GestureRequest& r : requests) {
    std::vector<UnitInfo> units = library.unitsFor(r.function);
    if (units.empty())
      return Error{"no unit in the motion database performs '" + r.function + "' (it has: " + joined(library.functions()) + ")"};
    std::stable_sort(units.begin(), units.end(), [&](const UnitInfo& a, const UnitInfo& b) {
      return std::abs(a.intensity - r.intensity) < std::abs(b.intensity - r.intensity);
    });
    if (units.size() > 8) units.resize(8);
    std::vector<const UnitData*> list;
    for (const UnitInfo& info : units) {
      AVATARA_TRY(data, cache.get(info));
      list.push_back(data);
    }
    candidates.push_back(std::move(list));
  }
  return candidates;
}

struct Solution {
  std::vector<std::size_t> chosen;   // per request, the candidate taken
  std::vector<Placement> placements;  // per request, how it is entered
  double cost = 0;
};

// Dynamic programming: best[r][i] is the least cost of realising requests 0..r with candidate
// i for request r; the placement and the predecessor are kept to read the choice back, and the
// return to rest after the last gesture is costed too.
Solution solve(const SpliceContext& c, const Candidates& candidates, std::span<const GestureRequest> requests) {
  const std::size_t n = requests.size();
  std::vector<std::vector<double>> best(n);
  std::vector<std::vector<int>> from(n);
  std::vector<std::vector<Placement>> placed(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t m = candidates[r].size();
    best[r].assign(m, kInfinity), from[r].assign(m, -1), placed[r].resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      const UnitData& v = *candidates[r][i];
      const double own = c.options.intensityWeight * std::abs(v.info.intensity - requests[r].intensity);
      if (r == 0) {
        placed[r][i] = place(c, nullptr, 0, v, requests[r].stroke);
        best[r][i] = own + placed[r][i].cost;
        continue;
      }
      for (std::size_t h = 0; h < candidates[r - 1].size(); ++h) {
        if (!std::isfinite(best[r - 1][h])) continue;
        Placement p = place(c, candidates[r - 1][h], placed[r - 1][h].stroke, v, requests[r].stroke);
        const double total = best[r - 1][h] + own + p.cost;
        if (total < best[r][i]) best[r][i] = total, from[r][i] = int(h), placed[r][i] = p;
      }
    }
  }
  Solution s;
  if (n == 0) return s;
  std::size_t last = 0;
  double lastCost = kInfinity;
  for (std::size_t i = 0; i < candidates[n - 1].size(); ++i) {
    const UnitData& u = *candidates[n - 1][i];
    const double closing = c.rest ? blendCost(u, double(u.clip.frameCount()), *c.rest, 0, c.k) : 0.0;
    if (best[n - 1][i] + closing < lastCost) lastCost = best[n - 1][i] + closing, last = i;
  }
  s.cost = lastCost;
  s.chosen.assign(n, 0);
  s.chosen[n - 1] = last;
  for (std::size_t r = n - 1; r > 0; --r) s.chosen[r - 1] = std::size_t(from[r][s.chosen[r]]);
  for (std::size_t r = 0; r < n; ++r) s.placements.push_back(placed[r][s.chosen[r]]);
  return s;
}

// The chosen units on the time line, with rest motion before, between (where a placement goes
// through rest) and after them; returns when the performance ends.
double layOut(const SpliceContext& c, const Candidates& candidates, const Solution& s, std::span<const GestureRequest> requests,
              Timeline& timeline, std::vector<SplicedUnit>& units) {
  const std::size_t n = requests.size();
  double end = c.options.duration;
  if (c.rest) timeline.add(Segment::rest(c.rest, 0.0));
  for (std::size_t r = 0; r < n; ++r) {
    const UnitData* v = candidates[r][s.chosen[r]];
    const Placement& p = s.placements[r];
    if (r > 0 && p.viaRest && c.rest) {
      timeline.add(Segment::rest(c.rest, p.leavePrevious));
      units.back().end = std::min(units.back().end, p.leavePrevious);
    } else if (r > 0) {
      units.back().end = std::min(units.back().end, p.enter);
    }
    Segment segment;
    segment.data = v, segment.enter = p.enter, segment.stroke = p.stroke, segment.strokeSeconds = v->seconds(v->info.phases.stroke);
    segment.speedUp = p.speedUp, segment.enterFrame = p.enterFrame;
    if (!c.rest && r == 0) segment.enter = 0;
    timeline.add(segment);
    SplicedUnit su;
    su.unit = v->info.id, su.function = v->info.function, su.start = p.enter, su.stroke = p.stroke;
    su.end = endOf(*v, p.stroke), su.requested = requests[r].stroke, su.speedUp = p.speedUp;
    su.transitionCost = p.transitionCost, su.fromRest = p.viaRest, su.graphTransition = p.graph;
    units.push_back(su);
  }
  if (units.empty()) return end;
  // Back to rest as the last unit finishes.
  SplicedUnit& last = units.back();
  if (!c.rest) return std::max(end, last.end);
  const UnitData* u = candidates[n - 1][s.chosen[n - 1]];
  const double strokeEnd = last.stroke + u->seconds(u->info.phases.strokeEnd - u->info.phases.stroke);
  const double leave = std::max(strokeEnd, last.end - c.blend);
  timeline.add(Segment::rest(c.rest, leave));
  last.end = std::min(last.end, leave + c.blend);
  return std::max(end, leave + 2 * c.blend);
}

}  // namespace

Result<Splice> splice(const UnitLibrary& library, std::span<const GestureRequest> requestsIn, const SpliceOptions& options) {
  // The motion is sampled to its end: times beyond a performance's length would allocate for
  // them (and NaN would compare false everywhere), so they are refused here for every caller.
  constexpr double kLatest = limits::kMaxPerformanceSeconds;
  if (!(options.duration >= 0 && options.duration <= kLatest))
    return Error{"a spliced motion may last 0 to " + std::to_string(int(kLatest)) + " s (docs/limits.md)"};
  for (const GestureRequest& r : requestsIn) {
    if (!(r.stroke >= 0 && r.stroke <= kLatest))
      return Error{"gesture '" + r.function + "': the stroke time must be 0 to " + std::to_string(int(kLatest)) + " s (docs/limits.md)"};
    if (!(r.intensity >= 0 && r.intensity <= 1)) return Error{"gesture '" + r.function + "': the intensity must be 0 to 1"};
  }
  std::vector<GestureRequest> requests(requestsIn.begin(), requestsIn.end());
  std::stable_sort(requests.begin(), requests.end(), [](const auto& a, const auto& b) { return a.stroke < b.stroke; });

  UnitCache cache(library);
  SpliceContext c{library, options};
  c.k = std::max<std::size_t>(1, library.blendFrames());
  c.blend = double(c.k) / library.framesPerSecond();
  const std::vector<UnitInfo> rests = library.restUnits();
  if (!rests.empty()) {
    AVATARA_TRY(rest, cache.get(rests.front()));
    c.rest = rest;
  }
  AVATARA_TRY(candidates, gatherCandidates(library, cache, requests));
  if (!c.rest && requests.empty()) return Error{"the motion database has no rest unit to fill a performance without gestures"};
  const Solution solution = solve(c, candidates, requests);

  Splice out;
  out.cost = solution.cost;
  Timeline timeline(library.skeleton(), c.blend);
  const double end = layOut(c, candidates, solution, requests, timeline, out.units);
  out.clip = timeline.sample(end, library.framesPerSecond());
  return out;
}

}  // namespace avatara::motion
