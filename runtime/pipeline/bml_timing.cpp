#include "runtime/pipeline/bml_timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace avatara::pipeline::bml {

namespace {

// Two times closer than this are the same time (well under a frame).
constexpr double kTolerance = 1e-3;

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", t);
  return text;
}

// Points joined by equalities: value(x) = value(root(x)) + offset(x).
class Points {
 public:
  std::size_t add() {
    parent_.push_back(parent_.size());
    offset_.push_back(0.0);
    value_.emplace_back();
    source_.emplace_back();
    return parent_.size() - 1;
  }

  std::pair<std::size_t, double> find(std::size_t x) {
    double offset = 0.0;
    std::size_t root = x;
    while (parent_[root] != root) offset += offset_[root], root = parent_[root];
    // Path compression: point every member on the way straight at the root.
    double remaining = offset;
    while (parent_[x] != x) {
      const std::size_t next = parent_[x];
      const double step = offset_[x];
      parent_[x] = root, offset_[x] = remaining;
      remaining -= step;
      x = next;
    }
    return {root, offset};
  }

  std::optional<double> value(std::size_t x) {
    auto [root, offset] = find(x);
    if (!value_[root]) return std::nullopt;
    return *value_[root] + offset;
  }
  const std::string& source(std::size_t x) { return source_[find(x).first]; }

  // x is at t. An error when it already is elsewhere.
  Status set(std::size_t x, double t, const std::string& where, const std::string& name) {
    auto [root, offset] = find(x);
    if (value_[root]) {
      if (std::abs(*value_[root] + offset - t) <= kTolerance) return success();
      return Error{"the timing constraints conflict: " + where + " puts " + name + " at " + seconds(t) + ", but " +
                   source_[root] + " puts it at " + seconds(*value_[root] + offset)};
    }
    value_[root] = t - offset;
    source_[root] = where;
    return success();
  }

  // x is at y + c.
  Status join(std::size_t x, std::size_t y, double c, const std::string& where, const std::string& xName,
              const std::string& yName) {
    auto [rx, ox] = find(x);
    auto [ry, oy] = find(y);
    if (rx == ry) {
      if (std::abs(ox - (oy + c)) <= kTolerance) return success();
      return Error{"the timing constraints conflict: " + where + " puts " + xName + " " + seconds(oy + c - ox + 0.0) +
                   " away from where the other constraints on " + xName + " and " + yName + " put it"};
    }
    // value(rx) = value(ry) + (oy + c - ox)
    const double shift = oy + c - ox;
    if (value_[rx] && value_[ry] && std::abs(*value_[rx] - (*value_[ry] + shift)) > kTolerance)
      return Error{"the timing constraints conflict: " + where + " puts " + xName + " at " +
                   seconds(*value_[ry] + oy + c) + " (from " + source_[ry] + "), but " + source_[rx] + " puts it at " +
                   seconds(*value_[rx] + ox)};
    if (value_[rx] && !value_[ry]) value_[ry] = *value_[rx] - shift, source_[ry] = source_[rx];
    parent_[rx] = ry, offset_[rx] = shift;
    return success();
  }

  // How many points each root holds (a point alone is tied to nothing).
  std::vector<std::size_t> componentSizes() {
    std::vector<std::size_t> sizes(parent_.size(), 0);
    for (std::size_t i = 0; i < parent_.size(); ++i) ++sizes[find(i).first];
    return sizes;
  }

 private:
  std::vector<std::size_t> parent_;
  std::vector<double> offset_;
  std::vector<std::optional<double>> value_;
  std::vector<std::string> source_;
};

}  // namespace

std::optional<std::size_t> syncPointIndex(std::string_view name) {
  for (std::size_t i = 0; i < kSyncPoints.size(); ++i)
    if (kSyncPoints[i] == name) return i;
  return std::nullopt;
}

Result<std::vector<std::map<std::string, double>>> solveTiming(const TimingProblem& problem, double blockStart) {
  Points points;
  // Every behaviour's points as variables; a rigid behaviour's all joined to its start.
  std::vector<std::map<std::string, std::size_t>> index(problem.behaviours.size());
  auto name = [&](const PointRef& p) { return problem.behaviours[p.behaviour].id + ":" + p.point; };
  for (std::size_t b = 0; b < problem.behaviours.size(); ++b) {
    const TimedBehaviour& behaviour = problem.behaviours[b];
    if (behaviour.rigid) {
      const std::size_t start = points.add();
      index[b]["start"] = start;
      const double local = behaviour.rigid->count("start") ? behaviour.rigid->at("start") : 0.0;
      for (const auto& [point, t] : *behaviour.rigid) {
        if (point == "start") continue;
        index[b][point] = points.add();
        AVATARA_CHECK(points.join(index[b][point], start, t - local, behaviour.where, behaviour.id + ":" + point,
                                  behaviour.id + ":start"));
      }
    } else {
      for (std::string_view p : kSyncPoints) index[b][std::string(p)] = points.add();
    }
  }
  auto variable = [&](const PointRef& p) -> Result<std::size_t> {
    auto it = index[p.behaviour].find(p.point);
    if (it == index[p.behaviour].end()) return Error{"behaviour " + problem.behaviours[p.behaviour].id + " has no sync point '" + p.point + "'"};
    return it->second;
  };

  std::vector<const TimingConstraint*> orders;
  for (const TimingConstraint& c : problem.constraints) {
    if (c.kind != TimingConstraint::Kind::Equal) {
      orders.push_back(&c);
      continue;
    }
    AVATARA_TRY(x, variable(c.point));
    if (c.time) {
      AVATARA_CHECK(points.set(x, blockStart + *c.time + c.offset, c.where, name(c.point)));
    } else {
      AVATARA_TRY(y, variable(c.reference));
      AVATARA_CHECK(points.join(x, y, c.offset, c.where, name(c.point), name(c.reference)));
    }
  }
  auto anchor = [&](const TimingConstraint& c) -> std::optional<double> {
    if (c.time) return blockStart + *c.time + c.offset;
    if (auto y = variable(c.reference); y)
      if (auto v = points.value(*y)) return *v + c.offset;
    return std::nullopt;
  };

  auto known = [&](std::size_t b) {
    std::size_t n = 0;
    for (const auto& [p, x] : index[b]) n += points.value(x).has_value();
    return n;
  };
  // Fills an elastic behaviour's open points from its shape, around the ones it has.
  // The points each behaviour had from constraints when its shape filled the rest.
  std::vector<std::array<bool, 7>> given(problem.behaviours.size(), std::array<bool, 7>{});
  auto fill = [&](std::size_t b) -> Status {
    const Shape& shape = problem.behaviours[b].shape;
    std::array<std::optional<double>, 7> t;
    for (std::size_t i = 0; i < 7; ++i) t[i] = points.value(index[b][std::string(kSyncPoints[i])]);
    for (std::size_t i = 0; i < 7; ++i) given[b][i] = t[i].has_value();
    std::array<std::optional<double>, 7> filled = t;
    for (std::size_t i = 0; i < 7; ++i) {
      if (t[i]) continue;
      std::optional<std::size_t> before, after;
      for (std::size_t j = i; j-- > 0;)
        if (t[j]) { before = j; break; }
      for (std::size_t j = i + 1; j < 7; ++j)
        if (t[j]) { after = j; break; }
      if (before && after) {
        const double span = shape[*after] - shape[*before];
        const double u = span > 1e-9 ? (shape[i] - shape[*before]) / span : 0.0;
        filled[i] = *t[*before] + u * (*t[*after] - *t[*before]);
      } else if (before) {
        filled[i] = *t[*before] + shape[i] - shape[*before];
      } else {
        filled[i] = *t[*after] - (shape[*after] - shape[i]);
      }
    }
    for (std::size_t i = 0; i < 7; ++i)
      if (!t[i])
        AVATARA_CHECK(points.set(index[b][std::string(kSyncPoints[i])], *filled[i], problem.behaviours[b].where,
                                 problem.behaviours[b].id + ":" + std::string(kSyncPoints[i])));
    return success();
  };

  for (;;) {
    bool progressed = false;
    // 1. A behaviour partly known takes the rest of its shape.
    for (std::size_t b = 0; b < problem.behaviours.size(); ++b) {
      const std::size_t k = known(b);
      if (!problem.behaviours[b].rigid && k > 0 && k < index[b].size()) {
        AVATARA_CHECK(fill(b));
        progressed = true;
      }
    }
    if (progressed) continue;
    // 2. An open point to come after a known one: the earliest time that allows. (One to come
    // before is placed as if unordered, which is as early as can be, and checked.)
    for (const TimingConstraint* c : orders) {
      if (c->kind != TimingConstraint::Kind::After) continue;
      AVATARA_TRY(x, variable(c->point));
      if (points.value(x)) continue;
      if (auto at = anchor(*c)) {
        AVATARA_CHECK(points.set(x, std::max(*at, blockStart), c->where, name(c->point)));
        progressed = true;
        break;
      }
    }
    if (progressed) continue;
    // 3. Speech left open follows the speech before it (one voice), from the block's start.
    double spoken = blockStart;
    for (std::size_t b = 0; b < problem.behaviours.size() && !progressed; ++b) {
      if (!problem.behaviours[b].rigid) continue;
      const std::size_t start = index[b]["start"], end = index[b].count("end") ? index[b]["end"] : start;
      if (auto e = points.value(end)) {
        spoken = std::max(spoken, *e);
        continue;
      }
      AVATARA_CHECK(points.set(start, spoken, problem.behaviours[b].where + " (after the speech before it)", problem.behaviours[b].id + ":start"));
      progressed = true;
    }
    if (progressed) continue;
    // 4. Any other behaviour starts with the block: one tied to nothing first, then the first
    // of a chain that reaches no time.
    std::optional<std::size_t> chained;
    const std::vector<std::size_t> sizes = points.componentSizes();
    for (std::size_t b = 0; b < problem.behaviours.size(); ++b) {
      if (known(b) > 0) continue;
      bool free = true;
      for (const auto& [p, x] : index[b]) free = free && sizes[points.find(x).first] == 1;
      if (!free) {
        if (!chained) chained = b;
        continue;
      }
      AVATARA_CHECK(points.set(index[b]["start"], blockStart, problem.behaviours[b].where + " (the block's start)",
                               problem.behaviours[b].id + ":start"));
      progressed = true;
    }
    if (progressed) continue;
    if (!chained) break;
    AVATARA_CHECK(points.set(index[*chained]["start"], blockStart, problem.behaviours[*chained].where + " (the block's start)",
                             problem.behaviours[*chained].id + ":start"));
  }

  std::vector<std::map<std::string, double>> times(problem.behaviours.size());
  for (std::size_t b = 0; b < problem.behaviours.size(); ++b)
    for (const auto& [p, x] : index[b]) times[b][p] = *points.value(x);

  for (const TimingConstraint* c : orders) {
    const double at = times[c->point.behaviour].at(c->point.point);
    const double bound = *anchor(*c);
    const bool before = c->kind == TimingConstraint::Kind::Before;
    if (before ? at > bound + kTolerance : at < bound - kTolerance)
      return Error{"the timing constraints conflict: " + c->where + " wants " + name(c->point) + " " +
                   (before ? "no later than " : "no earlier than ") + seconds(bound) + ", but the others put it at " +
                   seconds(at) + " (from " + points.source(index[c->point.behaviour][c->point.point]) + ")"};
  }
  // An elastic behaviour's points happen in their order.
  for (std::size_t b = 0; b < problem.behaviours.size(); ++b) {
    if (problem.behaviours[b].rigid) continue;
    auto at = [&](std::size_t i) { return times[b].at(std::string(kSyncPoints[i])); };
    std::optional<std::pair<std::size_t, std::size_t>> wrong;  // (earlier point, later point) out of order
    // Two points the file gave, if they are the ones out of order: they are what to fix.
    for (std::size_t i = 0; i < 7 && !wrong; ++i)
      for (std::size_t j = i + 1; j < 7 && !wrong; ++j)
        if (given[b][i] && given[b][j] && at(j) < at(i) - kTolerance) wrong = {i, j};
    for (std::size_t i = 1; i < 7 && !wrong; ++i)
      if (at(i) < at(i - 1) - kTolerance) wrong = {i - 1, i};
    if (wrong) {
      const std::string id = problem.behaviours[b].id;
      return Error{problem.behaviours[b].where + ": the timing constraints put " + id + ":" +
                   std::string(kSyncPoints[wrong->second]) + " (" + seconds(at(wrong->second)) + ") before " + id + ":" +
                   std::string(kSyncPoints[wrong->first]) + " (" + seconds(at(wrong->first)) +
                   "); a behaviour's sync points go start, ready, strokeStart, stroke, strokeEnd, relax, end"};
    }
  }
  return times;
}

}  // namespace avatara::pipeline::bml
