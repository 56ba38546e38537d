// The motion graph of Kovar, Gleicher and Pighin (2002) over a set of clips: a transition from
// frame i of clip A to frame j of clip B where the k frames from i look like the k frames from j
// — the point-cloud distance after the best rigid 2D alignment is a local minimum and under a
// threshold. Candidates come from a nearest-neighbour search in a tree of bounding boxes over
// the frames' pose features (motion matching's acceleration), so the build grows with N log N
// rather than N². Transitions that lead into dead ends are pruned: only those inside a
// strongly connected component of the graph are kept, so a walk can always go on.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/motion/point_cloud.h"

namespace avatara::motiondb {

struct GraphClip {
  const body::Clip* clip = nullptr;
  std::span<const float> features;  // poseFeatures() of the clip
};

struct GraphOptions {
  std::size_t window = 10;       // k, frames compared and blended over
  float threshold = 0.05f;       // largest point-cloud distance (rms, metres) of a transition
  std::size_t neighbours = 12;   // candidates examined per frame
  std::size_t workers = 0;       // threads searching; 0: one per core (the graph is the same for any)
};

struct GraphTransition {
  std::size_t fromClip = 0, fromFrame = 0, toClip = 0, toFrame = 0;  // clip indices into the input
  float cost = 0;
  motion::FloorTransform align;
};

struct GraphReport {
  std::vector<GraphTransition> transitions;  // kept, after pruning
  std::size_t frames = 0, candidates = 0, distances = 0, localMinima = 0, pruned = 0;
};

using GraphProgress = std::function<void(std::size_t done, std::size_t total)>;

GraphReport buildTransitionGraph(const body::Skeleton& skeleton, std::span<const GraphClip> clips, const GraphOptions& options,
                                 const GraphProgress& progress = {});

}  // namespace avatara::motiondb
