// The motion database's figures. Transition-graph build time at 1k, 10k and 100k frames, with
// the growth exponent fitted between them (budget: 100k frames ≤ 10 s, exponent well under 2);
// the larger sets are made from the real CMU captures and the authored gestures by mirroring
// and time-warping them. Splice latency for a 10-request schedule (budget ≤ 5 ms).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "bench_support.h"
#include "motiondb/clip_import.h"
#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "motiondb/pose_features.h"
#include "motiondb/transition_graph.h"
#include "runtime/body/bvh.h"
#include "runtime/body/rig.h"
#include "runtime/motion/splicer.h"

namespace {

using namespace avatara;

// A database in a temporary folder with the CMU captures and the authored gestures.
struct Library {
  bench::ScratchFolder folder{"avatara-bench"};  // first, so it goes last
  std::unique_ptr<motiondb::Database> db;
  std::unique_ptr<motiondb::DatabaseUnitLibrary> units;
  std::vector<body::Clip> clips;  // every clip, as stored
};

template <typename T>
T orExit(Result<T> r) {
  if (!r) std::fprintf(stderr, "%s\n", r.error().message.c_str()), std::exit(1);
  return std::move(r).value();
}

Library& library() {
  static Library l = [] {
    Library out;
    const model::Avatar& avatar = bench::sampleAvatar();
    out.db = std::make_unique<motiondb::Database>(
        orExit(motiondb::Database::create(out.folder.path / "bench.db", "makehuman", avatar.rig()->skeleton, avatar.jointMaps())));
    for (const char* name : {"BVH/01_01.bvh", "BVH/01_03.bvh", "BVH/Boxing_Toes.bvh"}) {
      const auto path = orExit(DataSearchPath::fromEnvironment().resolve(name, "/"));
      const auto motion = orExit(body::readBvh(path));
      orExit(out.db->importClip(orExit(motiondb::capturedClip(*out.db, path, motion.skeleton, motion.toClip(name)))));
    }
    for (const auto& entry : std::filesystem::directory_iterator(std::string(AVATARA_SOURCE_DIR) + "/samples/motions"))
      if (entry.path().extension() == ".xml") orExit(out.db->importClip(orExit(motiondb::authoredClip(*out.db, entry.path()))));
    orExit(out.db->buildGraph({}));
    for (const auto& row : orExit(out.db->clips())) out.clips.push_back(orExit(out.db->clipMotion(row.id)));
    out.units = orExit(motiondb::DatabaseUnitLibrary::load(*out.db));
    return out;
  }();
  return l;
}

// The clip seen in a mirror (left and right swapped across the body's midplane).
body::Clip mirrored(const body::Skeleton& skeleton, const body::Clip& clip) {
  std::vector<std::size_t> partner(skeleton.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    std::string name = skeleton.joints[j].name;
    if (auto p = name.find("_left"); p != std::string::npos) name.replace(p, 5, "_right");
    else if (auto q = name.find("_right"); q != std::string::npos) name.replace(q, 6, "_left");
    partner[j] = skeleton.find(name).value_or(j);
  }
  body::Clip out = clip;
  for (std::size_t f = 0; f < clip.frameCount(); ++f)
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      const body::JointPose& from = clip.frame(f)[partner[j]];
      body::JointPose& to = out.poses[f * clip.jointCount + j];
      to.rotation = glm::quat(from.rotation.w, from.rotation.x, -from.rotation.y, -from.rotation.z);
      if (skeleton.joints[j].parent < 0) to.translation = {-from.translation.x, from.translation.y, from.translation.z};
    }
  return out;
}

// At least `frames` frames: the real clips, then mirrored and time-warped copies of them.
std::vector<body::Clip> motionSet(std::size_t frames) {
  const Library& l = library();
  const body::Skeleton& skeleton = l.db->skeleton();
  std::vector<body::Clip> out;
  std::size_t total = 0;
  // Stop when what is left is too short for a window (20 frames): the set is then that much short.
  for (int copy = 0; total + 20 <= frames; ++copy) {
    const float warp = 1.0f + 0.07f * float((copy / 2) % 7) * ((copy / 2) % 2 ? 1.0f : -1.0f);
    for (const body::Clip& clip : l.clips) {
      if (total + 20 > frames) break;
      body::Clip c = copy % 2 ? mirrored(skeleton, clip) : clip;
      c.frameTime *= warp;  // played slower or faster, then resampled to the common rate
      c = c.resampled(1.0f / clip.frameTime);
      const std::size_t keep = std::min(c.frameCount(), frames - total);
      c.poses.resize(keep * c.jointCount);
      total += keep;
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::map<std::int64_t, double>& buildSeconds() {
  static std::map<std::int64_t, double> seconds;
  return seconds;
}

void BM_TransitionGraphBuild(benchmark::State& state) {
  const body::Skeleton& skeleton = library().db->skeleton();
  const std::vector<body::Clip> clips = motionSet(std::size_t(state.range(0)));
  std::vector<std::vector<float>> features;
  for (const auto& c : clips) features.push_back(motiondb::poseFeatures(skeleton, c));
  std::vector<motiondb::GraphClip> input;
  for (std::size_t i = 0; i < clips.size(); ++i) input.push_back({&clips[i], features[i]});
  motiondb::GraphReport report;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    report = motiondb::buildTransitionGraph(skeleton, input, {});
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(report.transitions.data());
  }
  buildSeconds()[state.range(0)] = seconds;
  state.counters["frames"] = double(report.frames);
  state.counters["transitions"] = double(report.transitions.size());
  state.counters["distances"] = double(report.distances);
  state.counters["s"] = seconds;
  // The growth exponent: the least-squares slope of log time over log frames, sizes so far.
  if (buildSeconds().size() > 1) {
    double mx = 0, my = 0;
    for (const auto& [n, t] : buildSeconds()) mx += std::log(double(n)), my += std::log(t);
    mx /= double(buildSeconds().size()), my /= double(buildSeconds().size());
    double sxy = 0, sxx = 0;
    for (const auto& [n, t] : buildSeconds())
      sxy += (std::log(double(n)) - mx) * (std::log(t) - my), sxx += (std::log(double(n)) - mx) * (std::log(double(n)) - mx);
    state.counters["exponent"] = sxy / sxx;
  }
}
BENCHMARK(BM_TransitionGraphBuild)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Splice10Requests(benchmark::State& state) {
  const motion::UnitLibrary& units = *library().units;
  const char* functions[] = {"greeting", "offer", "point-addressee", "emphasis-beat", "reprimand",
                             "agreement", "uncertainty-shrug", "negation", "frustration", "offer"};
  std::vector<motion::GestureRequest> requests;
  for (int i = 0; i < 10; ++i) requests.push_back({functions[i], 1.0f, 1.0 + 1.3 * i});
  for (auto _ : state) {
    auto spliced = motion::splice(units, requests);
    if (!spliced) {
      state.SkipWithError(spliced.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(spliced->clip.poses.data());
  }
}
BENCHMARK(BM_Splice10Requests)->Unit(benchmark::kMillisecond);

}  // namespace
