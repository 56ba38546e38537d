// Gestures authored by hand as key poses (samples/motions/*.xml, docs/motion-database.md): each
// key names joint rotations added to a base pose (base="standing.xml", the pose gestures start
// and end in; the skeleton's rest pose without one); joints a key does not name are at the base.
// Between keys every angle follows a Catmull–Rom curve (zero velocity at the first and last
// key), so the motion eases through its keys instead of stopping at each. The file also says
// which communicative function the gesture performs and when its phases fall, the way a
// captured unit is annotated in the database.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"

namespace avatara::body {

struct KeyframedClip {
  Clip clip;                             // on the given skeleton, sampled at the given rate
  std::string function;                  // communicative function, e.g. "greeting"
  std::string gestureType;               // beat, deictic, iconic, metaphoric, emblem ("" if unsaid)
  float intensity = 1.0f;
  std::map<std::string, float> phases;   // BML sync point → seconds ("start" and "end" always)
  std::string description;
};

// The BML sync points in their order.
inline constexpr const char* kSyncPoints[] = {"start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"};

Result<KeyframedClip> loadKeyframedClip(const std::filesystem::path& file, const Skeleton& skeleton,
                                        float framesPerSecond = 30.0f);

}  // namespace avatara::body
