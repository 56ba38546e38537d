// Splicing gesture units into one body performance (paper section 4.4). For a schedule's
// gesture requests — a communicative function, an intensity, the time its stroke must land —
// choose one unit per request and how to get from each unit to the next (a transition found by
// the motion graph, a direct blend, or a detour through rest motion) so that the sum of
// transition costs, preparation speed-ups and timing errors is least: dynamic programming over
// the candidate units of consecutive requests. Each unit's preparation is time-warped so its
// stroke lands on its time; gaps are filled with looping rest motion, and the body returns to
// rest at the end.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/core/result.h"
#include "runtime/motion/unit_library.h"

namespace avatara::motion {

struct GestureRequest {
  std::string function;
  float intensity = 1.0f;
  double stroke = 0.0;  // seconds into the performance
};

struct SpliceOptions {
  double duration = 0.0;          // the performance lasts at least this long
  double maxSpeedUp = 1.8;        // a preparation plays at most this much faster than captured
  double restGap = 0.8;           // gaps at least this long (beyond the blends) go through rest
  double timingWeight = 10.0;     // cost per second a stroke misses its time
  double speedUpWeight = 0.05;    // cost per unit of speed-up beyond 1
  double intensityWeight = 0.05;  // cost per unit of intensity difference
  double minimumHold = 0.2;       // a stroke is held at least this long before the next motion takes over
  double holdCutWeight = 0.1;     // cost per second a stroke's hold is cut short
};

struct SplicedUnit {
  UnitId unit = 0;
  std::string function;
  double start = 0, stroke = 0, end = 0;  // seconds; `end` is where the next motion takes over
  double requested = 0;                   // the stroke's requested time
  double speedUp = 1.0;                   // of the preparation
  double transitionCost = 0;              // of the transition into this unit
  bool fromRest = false;                  // entered from rest motion
  bool graphTransition = false;           // entered through a transition stored in the graph
};

struct Splice {
  body::Clip clip;                 // on the library's skeleton, at its frame rate
  std::vector<SplicedUnit> units;  // in stroke order
  double cost = 0;
};

// An empty request list yields rest motion for options.duration. A function no unit performs
// is an error naming it and the functions the library has.
Result<Splice> splice(const UnitLibrary& library, std::span<const GestureRequest> requests, const SpliceOptions& options = {});

}  // namespace avatara::motion
