#include "motiondb/transition_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>

#include "motiondb/pose_features.h"

namespace avatara::motiondb {

namespace {

constexpr std::size_t D = kFeatureDimensions;
constexpr std::size_t kLeafSize = 8;

// A tree of axis-aligned boxes over feature vectors: median splits on the widest dimension.
class FeatureTree {
 public:
  FeatureTree(const std::vector<float>& points, std::size_t count) : points_(points) {
    order_.resize(count);
    std::iota(order_.begin(), order_.end(), 0);
    if (count) build(0, count);
  }

  // The `m` nearest points to `q` for which `accept` is true, nearest first (squared distances).
  template <typename Accept>
  void nearest(const float* q, std::size_t m, Accept accept, std::vector<std::pair<float, std::size_t>>& out) const {
    out.clear();
    if (nodes_.empty()) return;
    std::priority_queue<std::pair<float, std::size_t>> heap;  // the current m best, worst on top
    // Best-first over nodes by box distance.
    std::priority_queue<std::pair<float, std::size_t>, std::vector<std::pair<float, std::size_t>>, std::greater<>> open;
    open.emplace(0.0f, 0);
    while (!open.empty()) {
      const auto [bound, index] = open.top();
      open.pop();
      if (heap.size() == m && bound >= heap.top().first) break;
      const Node& n = nodes_[index];
      if (n.left == 0) {
        for (std::size_t i = n.begin; i < n.end; ++i) {
          const std::size_t p = order_[i];
          if (!accept(p)) continue;
          const float d = squared(q, &points_[p * D]);
          if (heap.size() < m) heap.emplace(d, p);
          else if (d < heap.top().first) heap.pop(), heap.emplace(d, p);
        }
        continue;
      }
      for (std::size_t child : {n.left, n.left + 1}) {
        const float b = boxDistance(q, nodes_[child]);
        if (heap.size() < m || b < heap.top().first) open.emplace(b, child);
      }
    }
    while (!heap.empty()) out.push_back(heap.top()), heap.pop();
    std::reverse(out.begin(), out.end());
  }

 private:
  struct Node {
    float lo[D], hi[D];
    std::size_t begin = 0, end = 0, left = 0;  // children at left and left + 1; 0: a leaf
  };

  static float squared(const float* a, const float* b) {
    float s = 0;
    for (std::size_t d = 0; d < D; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
    return s;
  }

  static float boxDistance(const float* q, const Node& n) {
    float s = 0;
    for (std::size_t d = 0; d < D; ++d) {
      const float e = q[d] < n.lo[d] ? n.lo[d] - q[d] : (q[d] > n.hi[d] ? q[d] - n.hi[d] : 0.0f);
      s += e * e;
    }
    return s;
  }

  void build(std::size_t begin, std::size_t end) {
    // Iterative, with an explicit stack: 100k frames make a deep tree.
    nodes_.push_back({});
    std::vector<std::size_t> stack = {0};
    nodes_[0].begin = begin, nodes_[0].end = end;
    while (!stack.empty()) {
      const std::size_t index = stack.back();
      stack.pop_back();
      Node& n = nodes_[index];
      std::fill(std::begin(n.lo), std::end(n.lo), std::numeric_limits<float>::max());
      std::fill(std::begin(n.hi), std::end(n.hi), std::numeric_limits<float>::lowest());
      for (std::size_t i = n.begin; i < n.end; ++i)
        for (std::size_t d = 0; d < D; ++d) {
          const float v = points_[order_[i] * D + d];
          n.lo[d] = std::min(n.lo[d], v), n.hi[d] = std::max(n.hi[d], v);
        }
      if (n.end - n.begin <= kLeafSize) continue;
      std::size_t axis = 0;
      for (std::size_t d = 1; d < D; ++d)
        if (n.hi[d] - n.lo[d] > n.hi[axis] - n.lo[axis]) axis = d;
      const std::size_t b = n.begin, e = n.end, mid = (b + e) / 2;
      std::nth_element(order_.begin() + long(b), order_.begin() + long(mid), order_.begin() + long(e),
                       [&](std::size_t x, std::size_t y) { return points_[x * D + axis] < points_[y * D + axis]; });
      const std::size_t left = nodes_.size();
      nodes_[index].left = left;  // n may move when nodes_ grows
      nodes_.push_back({});
      nodes_.push_back({});
      nodes_[left].begin = b, nodes_[left].end = mid;
      nodes_[left + 1].begin = mid, nodes_[left + 1].end = e;
      stack.push_back(left);
      stack.push_back(left + 1);
    }
  }

  const std::vector<float>& points_;
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
};

// Strongly connected components (Tarjan, iterative); returns the component of every node.
std::vector<std::size_t> components(const std::vector<std::vector<std::size_t>>& edges) {
  const std::size_t n = edges.size();
  constexpr std::size_t kUnseen = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> index(n, kUnseen), low(n, 0), component(n, kUnseen), stack;
  std::vector<bool> onStack(n, false);
  std::size_t counter = 0, count = 0;
  std::vector<std::pair<std::size_t, std::size_t>> calls;  // node, next edge
  for (std::size_t start = 0; start < n; ++start) {
    if (index[start] != kUnseen) continue;
    calls.emplace_back(start, 0);
    while (!calls.empty()) {
      auto& [v, e] = calls.back();
      if (e == 0 && index[v] == kUnseen) {
        index[v] = low[v] = counter++;
        stack.push_back(v);
        onStack[v] = true;
      }
      if (e < edges[v].size()) {
        const std::size_t w = edges[v][e++];
        if (index[w] == kUnseen) calls.emplace_back(w, 0);
        else if (onStack[w]) low[v] = std::min(low[v], index[w]);
        continue;
      }
      if (low[v] == index[v]) {
        std::size_t w;
        do {
          w = stack.back();
          stack.pop_back();
          onStack[w] = false;
          component[w] = count;
        } while (w != v);
        ++count;
      }
      const std::size_t done = v;
      calls.pop_back();
      if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[done]);
    }
  }
  return component;
}

}  // namespace

GraphReport buildTransitionGraph(const body::Skeleton& skeleton, std::span<const GraphClip> clips, const GraphOptions& options,
                                 const GraphProgress& progress) {
  GraphReport report;
  const std::size_t k = std::max<std::size_t>(1, options.window);
  const std::vector<std::size_t> joints = motion::poseJoints(skeleton);

  // All frames in one index space; a frame can start a window only if k frames follow.
  std::vector<std::size_t> clipOf, frameOf, firstOf(clips.size());
  std::vector<motion::PointClouds> clouds;
  std::vector<float> features;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    clouds.push_back(motion::pointClouds(skeleton, *clips[c].clip, joints));
    firstOf[c] = clipOf.size();
    const std::size_t frames = clips[c].clip->frameCount();
    report.frames += frames;
    for (std::size_t f = 0; f + k <= frames; ++f) {
      clipOf.push_back(c), frameOf.push_back(f);
      features.insert(features.end(), clips[c].features.begin() + long(f * D), clips[c].features.begin() + long((f + 1) * D));
    }
  }
  const std::size_t windows = clipOf.size();
  const FeatureTree tree(features, windows);

  const auto distance = [&](std::size_t a, std::size_t b) {
    ++report.distances;
    return motion::alignWindows(clouds[clipOf[a]], frameOf[a], clouds[clipOf[b]], frameOf[b], k);
  };
  // Neighbouring windows (i ± 1, j ± 1) that exist.
  const auto shifted = [&](std::size_t w, int by) -> std::size_t {
    const long f = long(frameOf[w]) + by;
    const std::size_t c = clipOf[w];
    if (f < 0 || f + long(k) > long(clips[c].clip->frameCount())) return windows;
    return firstOf[c] + std::size_t(f);
  };

  std::vector<GraphTransition> found;
  std::vector<std::pair<float, std::size_t>> near;
  for (std::size_t a = 0; a < windows; ++a) {
    if (progress && (a % 4096 == 0)) progress(a, windows);
    // Not the frames just around a itself: those are the clip playing on.
    const auto accept = [&](std::size_t b) {
      return clipOf[b] != clipOf[a] || (frameOf[b] + 2 * k <= frameOf[a] || frameOf[a] + 2 * k <= frameOf[b]);
    };
    tree.nearest(&features[a * D], options.neighbours, accept, near);
    report.candidates += near.size();
    for (const auto& [featureDistance, b] : near) {
      const motion::Alignment here = distance(a, b);
      if (here.distance > options.threshold) continue;
      // A local minimum of the distance over (i, j).
      bool minimum = true;
      for (int di = -1; di <= 1 && minimum; ++di)
        for (int dj = -1; dj <= 1 && minimum; ++dj) {
          if (di == 0 && dj == 0) continue;
          const std::size_t a2 = shifted(a, di), b2 = shifted(b, dj);
          if (a2 == windows || b2 == windows) continue;
          if (distance(a2, b2).distance < here.distance) minimum = false;
        }
      if (!minimum) continue;
      ++report.localMinima;
      found.push_back({clipOf[a], frameOf[a], clipOf[b], frameOf[b], here.distance, here.transform});
    }
  }
  if (progress) progress(windows, windows);

  // The graph: nodes at each clip's first and last frame and at every transition's ends,
  // edges along each clip and along each transition.
  std::vector<std::map<std::size_t, std::size_t>> nodes(clips.size());
  std::size_t nodeCount = 0;
  const auto node = [&](std::size_t c, std::size_t f) {
    auto [it, added] = nodes[c].emplace(f, nodeCount);
    if (added) ++nodeCount;
    return it->second;
  };
  for (std::size_t c = 0; c < clips.size(); ++c) node(c, 0), node(c, clips[c].clip->frameCount() - 1);
  for (const auto& t : found) node(t.fromClip, t.fromFrame), node(t.toClip, t.toFrame);
  std::vector<std::vector<std::size_t>> edges(nodeCount);
  for (const auto& inClip : nodes)
    for (auto it = inClip.begin(); std::next(it) != inClip.end(); ++it) edges[it->second].push_back(std::next(it)->second);
  for (const auto& t : found) edges[nodes[t.fromClip][t.fromFrame]].push_back(nodes[t.toClip][t.toFrame]);
  const std::vector<std::size_t> component = components(edges);
  for (const auto& t : found) {
    if (component[nodes[t.fromClip][t.fromFrame]] == component[nodes[t.toClip][t.toFrame]]) report.transitions.push_back(t);
    else ++report.pruned;
  }
  return report;
}

}  // namespace avatara::motiondb
