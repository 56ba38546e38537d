// BML 1.0's timing model for one block: every behaviour has seven sync points (start, ready,
// strokeStart, stroke, strokeEnd, relax, end), each may be tied to an absolute time, to another
// behaviour's sync point with an offset, or ordered before or after one; speech is rigid (its
// sync points are where its words are heard, moved together by its start). The solver puts
// every point on the block's clock or says which constraints conflict.
//
// How it decides what the file leaves open: equalities are joined first (a union-find whose
// members carry their offset from the root), so a point tied through any chain to an absolute
// time or a word is known. A behaviour with some points known fills the rest from its type's
// default shape (stretched between known points, shifted beyond them). What is still open is
// placed as BML says: at the earliest time an `after` constraint allows, a speech after the
// speech before it, and any other behaviour at the block's start.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/result.h"

namespace avatara::pipeline::bml {

inline constexpr std::array<std::string_view, 7> kSyncPoints = {"start", "ready", "strokeStart", "stroke",
                                                                "strokeEnd", "relax", "end"};
// The index of a standard sync point, or nothing.
std::optional<std::size_t> syncPointIndex(std::string_view name);

// Times of the seven points relative to each other, for a behaviour the file times only in part.
using Shape = std::array<double, 7>;

struct TimedBehaviour {
  std::string id;     // as the file names it (messages)
  std::string where;  // "file:line:column" of its element
  Shape shape{};      // elastic behaviours
  // Rigid behaviours (speech): every point's time from the behaviour's own start; its "start"
  // and "end" among them.
  std::optional<std::map<std::string, double>> rigid;
};

struct PointRef {
  std::size_t behaviour = 0;
  std::string point;
};

struct TimingConstraint {
  enum class Kind { Equal, Before, After };  // the point is at / no later than / no earlier than the anchor
  Kind kind = Kind::Equal;
  PointRef point;
  std::optional<double> time;  // the anchor: a time on the block's clock, or
  PointRef reference;          // another behaviour's point
  double offset = 0;           // seconds added to the anchor
  std::string where;           // "file:line:column: start=\"s1:tm1-0.25\"", for messages
};

struct TimingProblem {
  std::vector<TimedBehaviour> behaviours;
  std::vector<TimingConstraint> constraints;
};

// Per behaviour, each point's time on the block's clock (seconds; `blockStart` is the block's
// own start). An error names the constraints that cannot all hold.
Result<std::vector<std::map<std::string, double>>> solveTiming(const TimingProblem& problem, double blockStart = 0.0);

}  // namespace avatara::pipeline::bml
