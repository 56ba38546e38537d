// A whole avatar frame, channels to skinned mesh, as the player evaluates it: a face pose
// (every muscle, the jaw and the lids), a pose of the CMU walk retargeted onto the biped,
// forward kinematics, skinning of the 13,380-vertex body and the rigid eyes and teeth.
// Budget: ≤ 1 ms (DESIGN.md).
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "whole_frame.h"

namespace {

using namespace avatara;

void BM_WholeAvatarFrame(benchmark::State& state) {
  const model::Avatar& avatar = bench::sampleAvatar();
  auto face = face::loadFaceModel(avatar);
  if (!face) {
    state.SkipWithError(face.error().message.c_str());
    return;
  }
  bench::timeWholeFrames(state, avatar, *face);
  state.counters["vertices"] = double(avatar.vertexCount());
}
BENCHMARK(BM_WholeAvatarFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
