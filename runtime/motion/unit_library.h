// What the runtime needs from a motion database: units of body motion on one skeleton, each
// annotated with the communicative function it performs and its gesture phases (BML sync
// points), rest units to fill the gaps, and the transitions found between units. The runtime
// declares it; libavatara_motiondb implements it over SQLite.
#pragma once

#include <string>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"
#include "runtime/motion/point_cloud.h"

namespace avatara::motion {

using UnitId = long long;

// BML sync points, in frames from the unit's first frame.
struct SyncPoints {
  float start = 0, ready = 0, strokeStart = 0, stroke = 0, strokeEnd = 0, relax = 0, end = 0;
};

struct UnitInfo {
  UnitId id = 0;
  std::string function;       // "greeting", "offer", ..., "rest" for rest units
  float intensity = 1.0f;
  std::size_t frameCount = 0;
  SyncPoints phases;
};

// Leave `from` at its frame `fromFrame` and enter `to` at `toFrame` (unit frames), blending over
// the window the graph was built with; `align` takes the incoming unit's floor frame onto the
// outgoing one's.
struct UnitTransition {
  UnitId from = 0, to = 0;
  float fromFrame = 0, toFrame = 0;
  float cost = 0;
  FloorTransform align;
};

class UnitLibrary {
 public:
  virtual ~UnitLibrary() = default;

  virtual const body::Skeleton& skeleton() const = 0;
  virtual float framesPerSecond() const = 0;
  // Frames a transition blends over.
  virtual std::size_t blendFrames() const = 0;
  // Units annotated with `function` (none: an empty list).
  virtual std::vector<UnitInfo> unitsFor(const std::string& function) const = 0;
  virtual std::vector<UnitInfo> restUnits() const = 0;
  // Every function some unit performs, for messages.
  virtual std::vector<std::string> functions() const = 0;
  // The unit's frames on skeleton(), at framesPerSecond().
  virtual Result<body::Clip> motion(UnitId unit) const = 0;
  virtual std::vector<UnitTransition> transitions(UnitId from, UnitId to) const = 0;
};

}  // namespace avatara::motion
