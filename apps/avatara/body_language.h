// The body half of `say`: the schedule's gesture commands realised from a motion database —
// one unit per gesture, its stroke on its word, spliced with transitions and rest motion.
#pragma once

#include <string>

#include "runtime/body/skeleton.h"
#include "runtime/motion/splicer.h"
#include "runtime/pipeline/schedule.h"

namespace avatara::cli {

struct BodyLanguage {
  motion::Splice splice;
  body::Skeleton skeleton;
  std::vector<std::string> skipped;  // functions the database has no unit for
  // Seconds of motion before the speech starts, so the first gesture's preparation plays at
  // its captured speed even when its stroke falls on the first word. Stroke times in `splice`
  // are on the motion's clock (the schedule's plus the lead).
  double lead = 0.0;
};

// Gestures whose function no unit performs are skipped (listed), not guessed.
Result<BodyLanguage> realiseGestures(const std::string& database, const pipeline::Schedule& schedule, double duration);

}  // namespace avatara::cli
