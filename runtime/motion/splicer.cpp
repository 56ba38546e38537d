#include "runtime/motion/splicer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "runtime/motion/blend.h"

namespace avatara::motion {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A unit's frames and point clouds, fetched once per splice.
struct UnitData {
  UnitInfo info;
  body::Clip clip;
  PointClouds clouds;
  double seconds(float frames) const { return double(frames) * clip.frameTime; }
  double duration() const { return clip.duration(); }
};

class UnitCache {
 public:
  explicit UnitCache(const UnitLibrary& library) : library_(library), joints_(poseJoints(library.skeleton())) {}

  Result<const UnitData*> get(const UnitInfo& info) {
    auto found = units_.find(info.id);
    if (found != units_.end()) return found->second.get();
    AVATARA_TRY(clip, library_.motion(info.id));
    if (clip.frameCount() < 2) return Error{"unit " + std::to_string(info.id) + " has fewer than two frames"};
    auto data = std::make_unique<UnitData>();
    data->info = info;
    data->clip = std::move(clip);
    data->clouds = pointClouds(library_.skeleton(), data->clip, joints_);
    const UnitData* out = data.get();
    units_.emplace(info.id, std::move(data));
    return out;
  }

 private:
  const UnitLibrary& library_;
  std::vector<std::size_t> joints_;
  std::map<UnitId, std::unique_ptr<UnitData>> units_;
};

// The Kovar distance of leaving `a` at frame `fa` for `b` at frame `fb`, over k frames.
double blendCost(const UnitData& a, double fa, const UnitData& b, double fb, std::size_t k) {
  k = std::max<std::size_t>(1, std::min({k, a.clouds.frameCount(), b.clouds.frameCount()}));
  const auto window = [k](double f, std::size_t frames) {
    return std::size_t(std::clamp(std::lround(f), 0l, long(frames - k)));
  };
  return alignWindows(a.clouds, window(fa, a.clouds.frameCount()), b.clouds, window(fb, b.clouds.frameCount()), k).distance;
}

// Where a chosen unit sits on the performance's time line.
struct Placement {
  double enter = 0;       // the blend into the unit begins
  float enterFrame = 0;   // at this unit frame
  double stroke = 0;      // performance time of the stroke
  double speedUp = 1.0;   // of the part before the stroke
  double leavePrevious = 0;  // the previous motion is left at this time (== enter, or earlier via rest)
  double transitionCost = 0;
  bool viaRest = false, graph = false;
  double cost = kInfinity;
};

struct Context {
  const UnitLibrary& library;
  const SpliceOptions& options;
  const UnitData* rest = nullptr;
  double blend = 0;  // seconds
  std::size_t k = 1;
};

// The stroke time of a unit placed with its stroke at `stroke`.
double endOf(const UnitData& u, double stroke) { return stroke + u.duration() - u.seconds(u.info.phases.stroke); }

// The best way into unit `v` with its stroke requested at `wanted`, after `u` with its stroke at
// `uStroke` (or from the opening rest when `u` is null).
Placement place(const Context& c, const UnitData* u, double uStroke, const UnitData& v, double wanted) {
  Placement best;
  const double strokeSeconds = v.seconds(v.info.phases.stroke);

  // When v begins: `prep` seconds of it (at captured speed) before its stroke, not before
  // `earliest`; a preparation that does not fit is sped up, at most maxSpeedUp, and beyond
  // that the stroke lands late.
  const auto time = [&](Placement& p, double earliest, double prep) {
    p.speedUp = 1.0;
    p.stroke = wanted;
    p.enter = wanted - prep;
    if (p.enter < earliest) {
      const double room = wanted - earliest;
      p.speedUp = room > 1e-6 ? prep / room : kInfinity;
      if (p.speedUp > c.options.maxSpeedUp) {
        p.speedUp = c.options.maxSpeedUp;
        p.stroke = earliest + prep / p.speedUp;
      }
      p.enter = earliest;
    }
    if (!p.viaRest) p.leavePrevious = p.enter;
  };
  // holdUntil: the previous unit's stroke hold ends then; leaving it earlier costs.
  const auto consider = [&](Placement p, double holdUntil) {
    p.cost = p.transitionCost + c.options.timingWeight * std::abs(p.stroke - wanted) +
             c.options.speedUpWeight * std::abs(p.speedUp - 1.0) +
             c.options.holdCutWeight * std::max(0.0, holdUntil - p.leavePrevious);
    if (p.cost < best.cost) best = p;
  };

  if (!u) {
    Placement p;
    p.viaRest = true;
    p.transitionCost = c.rest ? blendCost(*c.rest, 0, v, 0, c.k) : 0.0;
    time(p, 0.0, strokeSeconds);
    consider(p, 0.0);
    return best;
  }

  const double uStrokeSeconds = u->seconds(u->info.phases.stroke);
  const double uEnd = endOf(*u, uStroke);
  const double uStrokeEnd = uStroke + u->seconds(u->info.phases.strokeEnd) - uStrokeSeconds;
  // The stroke's hold may be cut short, down to a minimum, when the next stroke is near.
  const double uEarliest = std::min(uStrokeEnd, uStroke + c.options.minimumHold);
  const double natural = wanted - strokeSeconds;

  // A detour through rest when the gap is long enough to show it.
  if (c.rest && natural - uEnd >= c.options.restGap + c.blend) {
    Placement p;
    p.viaRest = true;
    p.leavePrevious = std::max(uStrokeEnd, uEnd - c.blend);
    p.transitionCost = blendCost(*u, double(u->clip.frameCount()), *c.rest, 0, c.k) + blendCost(*c.rest, 0, v, 0, c.k);
    time(p, p.leavePrevious + c.blend, strokeSeconds);
    consider(p, uStrokeEnd);
  }
  // A direct blend from wherever u is when v begins (once u's stroke has been held its minimum).
  {
    Placement p;
    time(p, uEarliest, strokeSeconds);
    const double leave = std::min(p.enter, std::max(uEarliest, uEnd));
    p.transitionCost = blendCost(*u, u->info.phases.stroke + (leave - uStroke) / u->clip.frameTime, v, 0, c.k);
    consider(p, uStrokeEnd);
  }
  // Transitions the motion graph found from u's retraction into v's preparation.
  for (const UnitTransition& t : c.library.transitions(u->info.id, v.info.id)) {
    if (t.fromFrame < u->info.phases.stroke || t.toFrame > v.info.phases.strokeStart) continue;
    Placement p;
    p.graph = true;
    p.enterFrame = t.toFrame;
    p.transitionCost = t.cost;
    const double leave = uStroke + u->seconds(t.fromFrame) - uStrokeSeconds;
    if (leave < uEarliest) continue;
    // The graph fixes where u is left; v's preparation is warped to fit the time that leaves.
    const double prep = strokeSeconds - v.seconds(t.toFrame);
    const double room = wanted - leave;
    if (room <= 1e-6) continue;
    p.speedUp = prep / room;
    if (p.speedUp > c.options.maxSpeedUp || p.speedUp < 1.0 / c.options.maxSpeedUp) continue;
    p.enter = p.leavePrevious = leave;
    p.stroke = wanted;
    consider(p, uStrokeEnd);
  }
  return best;
}

// One stretch of the time line: a unit from its entry, or looping rest motion.
struct Segment {
  const UnitData* data = nullptr;
  bool loop = false;
  double enter = 0;
  double stroke = 0, strokeSeconds = 0, speedUp = 1;
  float enterFrame = 0;
  FloorTransform align;

  static Segment rest(const UnitData* data, double enter) {
    Segment s;
    s.data = data, s.loop = true, s.enter = enter;
    return s;
  }

  double unitTime(double t) const {
    if (loop) {
      const double d = data->duration();
      return d > 0 ? std::fmod(std::max(0.0, t - enter), d) : 0.0;
    }
    const double tau = t < stroke ? strokeSeconds - (stroke - t) * speedUp : strokeSeconds + (t - stroke);
    return std::clamp(tau, data->seconds(enterFrame), data->duration());
  }
};

class Timeline {
 public:
  Timeline(const body::Skeleton& skeleton, double blend) : skeleton_(skeleton), blend_(blend) {}

  // Adds a segment, aligning its root on the floor with the motion it takes over from.
  void add(Segment segment) {
    if (!segments_.empty()) {
      std::vector<body::JointPose> before(skeleton_.size()), incoming(skeleton_.size());
      pose(segments_.size() - 1, segment.enter, before);
      segment.data->clip.sample(float(segment.unitTime(segment.enter)), incoming);
      segment.align = rootAlignment(before, incoming);
    }
    segments_.push_back(segment);
  }

  void pose(double t, std::span<body::JointPose> out) const {
    std::size_t k = 0;
    while (k + 1 < segments_.size() && segments_[k + 1].enter <= t) ++k;
    pose(k, t, out);
  }

 private:
  void pose(std::size_t k, double t, std::span<body::JointPose> out) const {
    const Segment& s = segments_[k];
    s.data->clip.sample(float(s.unitTime(t)), out);
    alignPose(out, skeleton_, s.align);
    if (k == 0 || t >= s.enter + blend_) return;
    std::vector<body::JointPose> previous(out.size());
    pose(k - 1, t, previous);
    const std::vector<body::JointPose> incoming(out.begin(), out.end());
    blendPoses(previous, incoming, easeInOut(float((t - s.enter) / blend_)), out);
  }

  // The floor transform that puts the incoming root where the outgoing one is, facing the same way.
  FloorTransform rootAlignment(std::span<const body::JointPose> before, std::span<const body::JointPose> incoming) const {
    for (std::size_t j = 0; j < skeleton_.size(); ++j) {
      if (skeleton_.joints[j].parent >= 0) continue;
      const auto heading = [](const glm::quat& q) {
        const glm::vec3 f = q * glm::vec3(0, 0, 1);
        return std::atan2(f.x, f.z);
      };
      FloorTransform turn{heading(before[j].rotation) - heading(incoming[j].rotation), 0, 0};
      const glm::vec3 turned = turn.apply(incoming[j].translation);
      turn.x = before[j].translation.x - turned.x;
      turn.z = before[j].translation.z - turned.z;
      return turn;
    }
    return {};
  }

  const body::Skeleton& skeleton_;
  double blend_;
  std::vector<Segment> segments_;
};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace

Result<Splice> splice(const UnitLibrary& library, std::span<const GestureRequest> requestsIn, const SpliceOptions& options) {
  std::vector<GestureRequest> requests(requestsIn.begin(), requestsIn.end());
  std::stable_sort(requests.begin(), requests.end(), [](const auto& a, const auto& b) { return a.stroke < b.stroke; });

  UnitCache cache(library);
  Context c{library, options};
  c.k = std::max<std::size_t>(1, library.blendFrames());
  c.blend = double(c.k) / library.framesPerSecond();
  const std::vector<UnitInfo> rests = library.restUnits();
  if (!rests.empty()) {
    AVATARA_TRY(rest, cache.get(rests.front()));
    c.rest = rest;
  }

  // Candidates per request: the units performing its function, nearest in intensity first.
  std::vector<std::vector<const UnitData*>> candidates;
  for (const GestureRequest& r : requests) {
    if (r.stroke < 0 || !std::isfinite(r.stroke))
      return Error{"gesture '" + r.function + "': the stroke time must be a time ≥ 0 s"};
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

  // Dynamic programming: best[r][i] is the least cost of realising requests 0..r with
  // candidate i for request r; the placement and the predecessor are kept to read back.
  const std::size_t n = requests.size();
  std::vector<std::vector<double>> best(n), stroke(n);
  std::vector<std::vector<int>> from(n);
  std::vector<std::vector<Placement>> placed(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t m = candidates[r].size();
    best[r].assign(m, kInfinity), stroke[r].assign(m, 0), from[r].assign(m, -1), placed[r].resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      const UnitData& v = *candidates[r][i];
      const double own = options.intensityWeight * std::abs(v.info.intensity - requests[r].intensity);
      if (r == 0) {
        Placement p = place(c, nullptr, 0, v, requests[r].stroke);
        best[r][i] = own + p.cost, stroke[r][i] = p.stroke, placed[r][i] = p;
        continue;
      }
      for (std::size_t h = 0; h < candidates[r - 1].size(); ++h) {
        if (!std::isfinite(best[r - 1][h])) continue;
        Placement p = place(c, candidates[r - 1][h], stroke[r - 1][h], v, requests[r].stroke);
        const double total = best[r - 1][h] + own + p.cost;
        if (total < best[r][i]) best[r][i] = total, stroke[r][i] = p.stroke, from[r][i] = int(h), placed[r][i] = p;
      }
    }
  }

  std::vector<int> chosen(n, -1);
  Splice out;
  if (n > 0) {
    std::size_t last = 0;
    double lastCost = kInfinity;
    for (std::size_t i = 0; i < candidates[n - 1].size(); ++i) {
      const UnitData& u = *candidates[n - 1][i];
      const double closing = c.rest ? blendCost(u, double(u.clip.frameCount()), *c.rest, 0, c.k) : 0.0;
      if (best[n - 1][i] + closing < lastCost) lastCost = best[n - 1][i] + closing, last = i;
    }
    out.cost = lastCost;
    chosen[n - 1] = int(last);
    for (std::size_t r = n - 1; r > 0; --r) chosen[r - 1] = from[r][std::size_t(chosen[r])];
  }

  // Lay the chosen units on the time line and sample it.
  const body::Skeleton& skeleton = library.skeleton();
  Timeline timeline(skeleton, c.blend);
  double end = options.duration;
  const UnitData* opening = c.rest ? c.rest : (n > 0 ? candidates[0][std::size_t(chosen[0])] : nullptr);
  if (!opening) return Error{"the motion database has no rest unit to fill a performance without gestures"};
  if (c.rest) {
    timeline.add(Segment::rest(c.rest, 0.0));
  }
  for (std::size_t r = 0; r < n; ++r) {
    const UnitData* v = candidates[r][std::size_t(chosen[r])];
    const Placement& p = placed[r][std::size_t(chosen[r])];
    if (r > 0 && p.viaRest && c.rest) {
      timeline.add(Segment::rest(c.rest, p.leavePrevious));
      out.units.back().end = std::min(out.units.back().end, p.leavePrevious);
    } else if (r > 0) {
      out.units.back().end = std::min(out.units.back().end, p.enter);
    }
    Segment s;
    s.data = v, s.enter = p.enter, s.stroke = p.stroke, s.strokeSeconds = v->seconds(v->info.phases.stroke);
    s.speedUp = p.speedUp, s.enterFrame = p.enterFrame;
    if (!c.rest && r == 0) s.enter = 0;
    timeline.add(s);
    SplicedUnit su;
    su.unit = v->info.id, su.function = v->info.function, su.start = p.enter, su.stroke = p.stroke;
    su.end = endOf(*v, p.stroke), su.requested = requests[r].stroke, su.speedUp = p.speedUp;
    su.transitionCost = p.transitionCost, su.fromRest = p.viaRest, su.graphTransition = p.graph;
    out.units.push_back(su);
  }
  if (!out.units.empty()) {
    // Back to rest as the last unit finishes.
    SplicedUnit& lastUnit = out.units.back();
    if (c.rest) {
      const UnitData* u = candidates[n - 1][std::size_t(chosen[n - 1])];
      const double strokeEnd = lastUnit.stroke + u->seconds(u->info.phases.strokeEnd - u->info.phases.stroke);
      const double leave = std::max(strokeEnd, lastUnit.end - c.blend);
      timeline.add(Segment::rest(c.rest, leave));
      lastUnit.end = std::min(lastUnit.end, leave + c.blend);
      end = std::max(end, leave + 2 * c.blend);
    } else {
      end = std::max(end, lastUnit.end);
    }
  }

  body::Clip& clip = out.clip;
  clip.name = "splice";
  clip.frameTime = 1.0f / library.framesPerSecond();
  clip.jointCount = skeleton.size();
  const std::size_t frames = std::size_t(std::ceil(end / clip.frameTime - 1e-6)) + 1;
  clip.poses.resize(frames * clip.jointCount);
  for (std::size_t f = 0; f < frames; ++f)
    timeline.pose(double(f) * clip.frameTime, std::span<body::JointPose>(clip.poses.data() + f * clip.jointCount, clip.jointCount));
  return out;
}

}  // namespace avatara::motion
