// The splicer's inner parts (splicer.h is the interface): units fetched once per splice, the
// cost of blending one into another, and where a chosen unit sits on the time line.
#pragma once

#include <limits>
#include <map>
#include <memory>

#include "runtime/motion/point_cloud.h"
#include "runtime/motion/splicer.h"

namespace avatara::motion::detail {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A unit's frames and point clouds, fetched once per splice.
struct UnitData {
  UnitInfo info;
  body::Clip clip;
  PointClouds clouds;
  double seconds(float frames) const { return double(frames) * clip.frameTime; }
  double duration() const { return clip.duration(); }
};

class UnitCache {
 public:
  explicit UnitCache(const UnitLibrary& library) : library_(library), joints_(poseJoints(library.skeleton())) {}

  Result<const UnitData*> get(const UnitInfo& info);

 private:
  const UnitLibrary& library_;
  std::vector<std::size_t> joints_;
  std::map<UnitId, std::unique_ptr<UnitData>> units_;
};

// The Kovar distance of leaving `a` at frame `fa` for `b` at frame `fb`, over k frames.
double blendCost(const UnitData& a, double fa, const UnitData& b, double fb, std::size_t k);

// Where a chosen unit sits on the performance's time line.
struct Placement {
  double enter = 0;       // the blend into the unit begins
  float enterFrame = 0;   // at this unit frame
  double stroke = 0;      // performance time of the stroke
  double speedUp = 1.0;   // of the part before the stroke
  double leavePrevious = 0;  // the previous motion is left at this time (== enter, or earlier via rest)
  double transitionCost = 0;
  bool viaRest = false, graph = false;
  double cost = kInfinity;
};

struct SpliceContext {
  const UnitLibrary& library;
  const SpliceOptions& options;
  const UnitData* rest = nullptr;
  double blend = 0;  // seconds
  std::size_t k = 1;
};

// When a unit placed with its stroke at `stroke` ends.
double endOf(const UnitData& u, double stroke);

// The best way into unit `v` with its stroke requested at `wanted`, after `u` with its stroke at
// `uStroke` (or from the opening rest when `u` is null): directly, through rest, or through a
// transition of the motion graph, each timed and costed.
Placement place(const SpliceContext& c, const UnitData* u, double uStroke, const UnitData& v, double wanted);

}  // namespace avatara::motion::detail
