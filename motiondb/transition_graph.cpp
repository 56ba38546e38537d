#include "motiondb/transition_graph.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <thread>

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

  // The search's queues, kept between searches so that a search allocates nothing.
  struct Scratch {
    std::vector<std::pair<float, std::size_t>> best;  // a max-heap: the current m best, worst on top
    std::vector<std::pair<float, std::size_t>> open;  // a min-heap of nodes by box distance
  };

  // The `m` nearest points to `q` for which `accept` is true, nearest first (squared distances).
  template <typename Accept>
  void nearest(const float* q, std::size_t m, Accept accept, Scratch& scratch, std::vector<std::pair<float, std::size_t>>& out) const {
    out.clear();
    if (nodes_.empty()) return;
    auto& best = scratch.best;
    auto& open = scratch.open;
    best.clear(), open.clear();
    const auto later = std::greater<>();
    // Best-first over nodes by box distance.
    open.emplace_back(0.0f, 0);
    while (!open.empty()) {
      std::pop_heap(open.begin(), open.end(), later);
      const auto [bound, index] = open.back();
      open.pop_back();
      if (best.size() == m && bound >= best.front().first) break;
      const Node& n = nodes_[index];
      if (n.left == 0) {
        for (std::size_t i = n.begin; i < n.end; ++i) {
          const std::size_t p = order_[i];
          if (!accept(p)) continue;
          const float d = squared(q, &points_[p * D]);
          if (best.size() < m) {
            best.emplace_back(d, p);
            std::push_heap(best.begin(), best.end());
          } else if (d < best.front().first) {
            std::pop_heap(best.begin(), best.end());
            best.back() = {d, p};
            std::push_heap(best.begin(), best.end());
          }
        }
        continue;
      }
      for (std::size_t child : {n.left, n.left + 1}) {
        const float b = boxDistance(q, nodes_[child]);
        if (best.size() < m || b < best.front().first) {
          open.emplace_back(b, child);
          std::push_heap(open.begin(), open.end(), later);
        }
      }
    }
    std::sort_heap(best.begin(), best.end());  // ascending: nearest first
    out.assign(best.begin(), best.end());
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
    return motion::alignWindows(clouds[clipOf[a]], frameOf[a], clouds[clipOf[b]], frameOf[b], k);
  };
  // Neighbouring windows (i ± 1, j ± 1) that exist.
  const auto shifted = [&](std::size_t w, int by) -> std::size_t {
    const long f = long(frameOf[w]) + by;
    const std::size_t c = clipOf[w];
    if (f < 0 || f + long(k) > long(clips[c].clip->frameCount())) return windows;
    return firstOf[c] + std::size_t(f);
  };

  // Each window's search is independent of every other's: the windows are dealt out in blocks
  // to one worker per core, each with its own scratch and findings, and the findings are put
  // back in window order, so the graph is the same whatever the number of workers.
  struct Worker {
    FeatureTree::Scratch scratch;
    std::vector<std::pair<float, std::size_t>> near;
    std::vector<std::pair<std::size_t, GraphTransition>> found;  // with the window it starts from
    std::size_t candidates = 0, distances = 0, localMinima = 0;
  };
  constexpr std::size_t kBlock = 512;
  const std::size_t blocks = (windows + kBlock - 1) / kBlock;
  std::atomic<std::size_t> nextBlock{0}, doneWindows{0};
  // The calling thread reports progress between its blocks (the callback need not be thread-safe).
  const auto work = [&](Worker& worker, bool reports) {
    for (std::size_t block; (block = nextBlock.fetch_add(1)) < blocks;) {
      const std::size_t end = std::min(windows, (block + 1) * kBlock);
      for (std::size_t a = block * kBlock; a < end; ++a) {
        // Not the frames just around a itself: those are the clip playing on.
        const auto accept = [&](std::size_t b) {
          return clipOf[b] != clipOf[a] || (frameOf[b] + 2 * k <= frameOf[a] || frameOf[a] + 2 * k <= frameOf[b]);
        };
        tree.nearest(&features[a * D], options.neighbours, accept, worker.scratch, worker.near);
        worker.candidates += worker.near.size();
        for (const auto& [featureDistance, b] : worker.near) {
          ++worker.distances;
          const motion::Alignment here = distance(a, b);
          if (here.distance > options.threshold) continue;
          // A local minimum of the distance over (i, j). Distances within kTie of each other
          // are equal (a flat stretch, as where two clips repeat each other): rounding must not
          // decide, so of equals the one earlier in (i, j) wins, and a flat stretch gives one
          // transition, not one per frame or a number set by arithmetic noise.
          constexpr float kTie = 1e-4f;  // metres rms: a tenth of a millimetre
          bool minimum = true;
          for (int di = -1; di <= 1 && minimum; ++di)
            for (int dj = -1; dj <= 1 && minimum; ++dj) {
              if (di == 0 && dj == 0) continue;
              const std::size_t a2 = shifted(a, di), b2 = shifted(b, dj);
              if (a2 == windows || b2 == windows) continue;
              ++worker.distances;
              const float there = distance(a2, b2).distance;
              const bool earlier = di < 0 || (di == 0 && dj < 0);
              if (there < here.distance - kTie || (earlier && there <= here.distance + kTie)) minimum = false;
            }
          if (!minimum) continue;
          ++worker.localMinima;
          worker.found.push_back({a, {clipOf[a], frameOf[a], clipOf[b], frameOf[b], here.distance, here.transform}});
        }
      }
      doneWindows += end - block * kBlock;
      if (reports && progress) progress(doneWindows.load(), windows);
    }
  };
  const std::size_t cores = options.workers ? options.workers : std::thread::hardware_concurrency();
  const std::size_t threads = std::clamp<std::size_t>(cores, 1, std::max<std::size_t>(1, blocks));
  std::vector<Worker> workers(threads);
  {
    std::vector<std::jthread> helpers;
    for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back([&, t] { work(workers[t], false); });
    work(workers[0], true);
  }  // the helpers are joined here
  std::vector<std::pair<std::size_t, GraphTransition>> numbered;
  for (Worker& w : workers) {
    report.candidates += w.candidates, report.distances += w.distances, report.localMinima += w.localMinima;
    numbered.insert(numbered.end(), w.found.begin(), w.found.end());
  }
  std::stable_sort(numbered.begin(), numbered.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<GraphTransition> found;
  found.reserve(numbered.size());
  for (auto& [window, transition] : numbered) found.push_back(transition);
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
