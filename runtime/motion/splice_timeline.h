// The spliced performance's time line: stretches of units (entered at a frame, their
// preparation warped so the stroke lands on time) and of looping rest motion, each aligned on
// the floor with the motion it takes over from and blended in over the transition window.
#pragma once

#include <span>
#include <vector>

#include "runtime/motion/splice_detail.h"

namespace avatara::motion::detail {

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

  // The unit's own time at performance time t.
  double unitTime(double t) const;
};

class Timeline {
 public:
  Timeline(const body::Skeleton& skeleton, double blend) : skeleton_(skeleton), blend_(blend) {}

  // Adds a segment, aligning its root on the floor with the motion it takes over from.
  void add(Segment segment);
  // The pose at performance time t.
  void pose(double t, std::span<body::JointPose> out) const;
  // Every frame from 0 to `end` at `framesPerSecond`, as a clip.
  body::Clip sample(double end, float framesPerSecond) const;

 private:
  void pose(std::size_t k, double t, std::span<body::JointPose> out) const;
  // The floor transform that puts the incoming root where the outgoing one is, facing the same way.
  FloorTransform rootAlignment(std::span<const body::JointPose> before, std::span<const body::JointPose> incoming) const;

  const body::Skeleton& skeleton_;
  double blend_;
  std::vector<Segment> segments_;
};

}  // namespace avatara::motion::detail
