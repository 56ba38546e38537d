// The body half of a performance: the schedule's gesture commands realised from a unit library
// (a motion database) — one unit per gesture, its stroke on its word, spliced with transitions
// and rest motion.
#pragma once

#include <string>
#include <vector>

#include "runtime/body/skeleton.h"
#include "runtime/motion/splicer.h"
#include "runtime/pipeline/schedule.h"

namespace avatara::player {

struct BodyLanguage {
  motion::Splice splice;
  body::Skeleton skeleton;          // the library's, which the spliced clip is on
  std::vector<std::string> skipped;  // functions the library has no unit for
  // Seconds of motion before the speech starts, so the first gesture's preparation plays at
  // its captured speed even when its stroke falls on the first word. Stroke times in `splice`
  // are on the motion's clock (the schedule's plus the lead).
  double lead = 0.0;
};

// Gestures whose function no unit performs are skipped (listed), not guessed. The motion lasts
// at least `duration` seconds of the schedule.
Result<BodyLanguage> realiseGestures(const motion::UnitLibrary& library, const pipeline::Schedule& schedule, double duration);

}  // namespace avatara::player
