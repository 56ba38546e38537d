// Where a face is not symmetric though its author meant it to be: muscles and rotators written
// on both sides whose partner is not the mirror image of the other, sided muscles with no
// partner at all, and _left/_right regions that are not each other's reflection. A lopsided
// smile otherwise shows only in a render.
#pragma once

#include <string>
#include <vector>

#include "runtime/face/muscle_layout.h"

namespace avatara::face {

struct SymmetryDifference {
  std::string element;  // the muscle, rotator or region (the left one of a pair)
  std::string partner;  // its partner on the other side, or empty when it has none
  std::string what;     // "insertion 2.1 mm off its mirror", "no partner on the right"...
};

// On a layout as its file holds it (before mirrorPartners, which would make every derived
// partner a perfect mirror). Differences below `tolerance` (mesh units, and radians for
// angles) are not reported.
std::vector<SymmetryDifference> symmetryReport(const MuscleLayout& layout, float tolerance = 1e-4f);

}  // namespace avatara::face
