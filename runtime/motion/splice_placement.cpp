#include "runtime/motion/splice_detail.h"

#include <algorithm>
#include <cmath>

namespace avatara::motion::detail {

Result<const UnitData*> UnitCache::get(const UnitInfo& info) {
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

double blendCost(const UnitData& a, double fa, const UnitData& b, double fb, std::size_t k) {
  k = std::max<std::size_t>(1, std::min({k, a.clouds.frameCount(), b.clouds.frameCount()}));
  const auto window = [k](double f, std::size_t frames) {
    return std::size_t(std::clamp(std::lround(f), 0l, long(frames - k)));
  };
  return alignWindows(a.clouds, window(fa, a.clouds.frameCount()), b.clouds, window(fb, b.clouds.frameCount()), k).distance;
}

double endOf(const UnitData& u, double stroke) { return stroke + u.duration() - u.seconds(u.info.phases.stroke); }

Placement place(const SpliceContext& c, const UnitData* u, double uStroke, const UnitData& v, double wanted) {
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

}  // namespace avatara::motion::detail
