// A whole avatar frame, channels to skinned mesh, as the player evaluates it: a face pose
// (every muscle, the jaw and the lids), a pose of the CMU walk retargeted onto the biped,
// forward kinematics, skinning of the 13,380-vertex body and the rigid eyes and teeth.
// Budget: ≤ 1 ms (DESIGN.md).
#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>

#include "bench_support.h"
#include "runtime/body/fold_relaxation.h"
#include "runtime/body/shoulder_volume.h"
#include "runtime/core/angles.h"
#include "whole_frame.h"

namespace {

using namespace avatara;

// Boxing_Toes retargeted onto the sample's biped, its pose at `seconds`.
Result<std::vector<body::JointPose>> boxingPose(const model::Avatar& avatar, float seconds) {
  auto clip = bench::retargetedCapture(avatar, "BVH/Boxing_Toes.bvh");
  if (!clip) return clip.error();
  std::vector<body::JointPose> pose(avatar.rig()->skeleton.size());
  clip->clip.sample(seconds, pose);
  return pose;
}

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

// The shoulders' volume corrective alone (body::ShoulderVolume, part of every frame above), on
// the skin with the right arm brought forward and across as in a boxing guard.
void BM_ShoulderVolume(benchmark::State& state) {
  const model::Avatar& avatar = bench::sampleAvatar();
  const body::Rig* rig = avatar.rig();
  if (!rig) return state.SkipWithError("the sample avatar has no rig");
  const geometry::Mesh& skin = avatar.meshAt(*avatar.meshIndex(rig->mesh))->mesh;
  const body::ShoulderVolume volume(rig->shoulders, rig->inverseBind, skin.positions, skin.triangles, rig->weights);
  std::vector<body::JointPose> pose = body::restPose(rig->skeleton);
  pose[*rig->skeleton.find("upperarm_right")].rotation =
      glm::angleAxis(-80.0f * kDegree, glm::vec3(1, 0, 0)) * glm::angleAxis(-40.0f * kDegree, glm::vec3(0, 1, 0));
  std::vector<glm::mat4> joints(rig->skeleton.size());
  body::poseBody(rig->skeleton, rig->shoulders, pose, joints);
  player::AvatarEvaluator evaluator(avatar, nullptr);
  evaluator.setLinearSkinningOnly(true);  // skinned, not yet corrected
  model::AvatarFrame frame = model::restFrame(avatar);
  evaluator.evaluate(nullptr, joints, frame);
  const std::vector<glm::vec3> skinned = frame.meshes[*avatar.meshIndex(rig->mesh)].positions;
  std::vector<glm::vec3> positions = skinned;
  for (auto _ : state) {
    state.PauseTiming();
    std::copy(skinned.begin(), skinned.end(), positions.begin());
    state.ResumeTiming();
    volume.apply(joints, positions);
    benchmark::DoNotOptimize(positions.data());
  }
  state.counters["vertices"] = double(volume.vertices());
}
BENCHMARK(BM_ShoulderVolume)->Unit(benchmark::kMicrosecond);

// The crease corrective alone (body::FoldRelaxation, part of every frame above), on the skin
// as linear blending leaves it: standing (range 0: nothing folds, so only the test of each
// watched triangle), and with the head bowed 30° and the right hand's fingers curled 80° at
// each knuckle (range 1: the chin and the fist fold).
// Range 2: the boxing capture's left punch at 5.78 s, the arm reaching forward across the
// chest, where smoothing leaves the web of skin between them folded and FoldRelaxation rebuilds
// it from its rest edges (its costliest frame in the capture's first 24 s). Range 3: its deep
// crouch at 28.60 s, the thighs pressed on the calves, where what is left behind the knees is
// untangled.
void BM_FoldRelaxation(benchmark::State& state) {
  const model::Avatar& avatar = bench::sampleAvatar();
  const body::Rig* rig = avatar.rig();
  if (!rig) return state.SkipWithError("the sample avatar has no rig");
  const geometry::Mesh& skin = avatar.meshAt(*avatar.meshIndex(rig->mesh))->mesh;
  body::FoldRelaxation folds(skin.positions, skin.triangles, rig->weights);
  std::vector<body::JointPose> pose = body::restPose(rig->skeleton);
  if (state.range(0) >= 2) {  // the punch, or the crouch where the knees press
    auto boxing = boxingPose(avatar, state.range(0) == 2 ? 5.78f : 28.60f);
    if (!boxing) return state.SkipWithError(boxing.error().message.c_str());
    pose = std::move(boxing).value();
  }
  if (state.range(0) == 1) {
    pose[*rig->skeleton.find("head")].rotation = glm::angleAxis(30.0f * kDegree, glm::vec3(1, 0, 0));
    for (const char* finger : {"index", "middle", "ring", "pinky"})
      for (const char* knuckle : {"_01_right", "_02_right", "_03_right"})
        if (auto j = rig->skeleton.find(std::string(finger) + knuckle)) pose[*j].rotation = glm::angleAxis(80.0f * kDegree, glm::vec3(0, 0, 1));
  }
  std::vector<glm::mat4> joints(rig->skeleton.size()), skinning(rig->skeleton.size());
  body::poseBody(rig->skeleton, rig->shoulders, pose, joints);
  for (std::size_t j = 0; j < joints.size(); ++j) skinning[j] = joints[j] * rig->inverseBind[j];
  player::AvatarEvaluator evaluator(avatar, nullptr);
  evaluator.setLinearSkinningOnly(true);  // skinned, not yet corrected
  model::AvatarFrame frame = model::restFrame(avatar);
  evaluator.evaluate(nullptr, joints, frame);
  const std::vector<glm::vec3> skinned = frame.meshes[*avatar.meshIndex(rig->mesh)].positions;
  const std::vector<glm::vec3> normals = frame.meshes[*avatar.meshIndex(rig->mesh)].normals;  // screening, as the evaluator does
  std::vector<glm::vec3> positions = skinned;
  const std::size_t before = folds.inverted(skinning, skinned);
  std::size_t after = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::copy(skinned.begin(), skinned.end(), positions.begin());
    state.ResumeTiming();
    after = folds.apply(skinning, positions, normals);
    benchmark::DoNotOptimize(positions.data());
  }
  state.counters["watched"] = double(folds.watched());
  state.counters["inverted"] = double(before);
  state.counters["left"] = double(after);
  state.counters["moved"] = double(folds.moved().size());
}
BENCHMARK(BM_FoldRelaxation)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

// The whole frame (the face, the shoulder rhythm and forward kinematics, skinning and every
// corrective) at a moment of the boxing capture.
void wholeAvatarFrameOfBoxing(benchmark::State& state, float seconds) {
  const model::Avatar& avatar = bench::sampleAvatar();
  auto face = face::loadFaceModel(avatar);
  auto punch = boxingPose(avatar, seconds);
  if (!face || !punch) return state.SkipWithError(!face ? face.error().message.c_str() : punch.error().message.c_str());
  const body::Rig& rig = *avatar.rig();
  face::FacePose facePose = face->rig.neutral();
  player::AvatarEvaluator evaluator(avatar, &face->rig);
  model::AvatarFrame frame = model::restFrame(avatar);
  std::vector<glm::mat4> joints(rig.skeleton.size());
  for (auto _ : state) {
    body::poseBody(rig.skeleton, rig.shoulders, *punch, joints);
    evaluator.evaluate(&facePose, joints, frame);
    benchmark::DoNotOptimize(frame.meshes[0].positions.data());
  }
}
// At the punch, where the creases cost most (the armpit's fold rebuilt).
void BM_WholeAvatarFramePunch(benchmark::State& state) { wholeAvatarFrameOfBoxing(state, 5.78f); }
BENCHMARK(BM_WholeAvatarFramePunch)->Unit(benchmark::kMicrosecond);
// In the deep crouch, where the back of a knee is untangled.
void BM_WholeAvatarFrameCrouch(benchmark::State& state) { wholeAvatarFrameOfBoxing(state, 28.60f); }
BENCHMARK(BM_WholeAvatarFrameCrouch)->Unit(benchmark::kMicrosecond);

}  // namespace
