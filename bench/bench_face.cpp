// The muscle face, one frame on the sample head: every channel active (26 linear muscles, the
// sphincter, the jaw and both eyelids), from the rest positions. Budget: ≤ 0.2 ms on one core.
// The second figure adds what a full frame also pays: the avatar's rest copy and the normals
// of every mesh the face moves.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "bench_support.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"

namespace {

using namespace avatara;

struct FaceFixture {
  face::FaceModel face;
  face::FacePose pose;
  model::AvatarFrame frame;
  FaceFixture() {
    auto loaded = face::loadFaceModel(bench::sampleAvatar());
    if (!loaded) {
      std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
      std::exit(1);
    }
    face = std::move(loaded).value();
    pose = face.rig.neutral();
    for (std::size_t i = 0; i < pose.values.size(); ++i)
      pose.values[i] = face.rig.rotator(i) ? 0.5f * face.rig.rotator(i)->maxAngle : 0.5f;
    frame = model::restFrame(bench::sampleAvatar());
  }
};

FaceFixture& fixture() {
  static FaceFixture f;
  return f;
}

void BM_FaceMusclesAndRotators(benchmark::State& state) {
  FaceFixture& f = fixture();
  model::MeshFrame& face = f.frame.meshes[f.face.rig.faceMesh()];
  const auto& rest = face.instance->mesh.positions;
  auto& skin = face.positions;
  for (auto _ : state) {
    std::copy(rest.begin(), rest.end(), skin.begin());
    f.face.rig.apply(f.pose, f.frame);
    benchmark::DoNotOptimize(skin.data());
    benchmark::ClobberMemory();
  }
  state.counters["bound_vertices"] = double(f.face.rig.boundVertexCount());
  state.counters["channels"] = double(f.face.rig.channelCount());
}
BENCHMARK(BM_FaceMusclesAndRotators)->Unit(benchmark::kMicrosecond);

void BM_FaceFrameWithNormals(benchmark::State& state) {
  FaceFixture& f = fixture();
  for (auto _ : state) {
    face::evaluate(bench::sampleAvatar(), f.face.rig, f.pose, f.frame);
    benchmark::DoNotOptimize(f.frame.meshes[0].normals.data());
  }
}
BENCHMARK(BM_FaceFrameWithNormals)->Unit(benchmark::kMicrosecond);

}  // namespace
