// A whole avatar frame as the player evaluates it: a face pose (every muscle half contracted,
// the rotators half turned), a pose of the CMU walk retargeted onto the biped, forward
// kinematics, skinning and the rigid attachments. Shared by the frame and level benchmarks.
#pragma once

#include <string>

#include <benchmark/benchmark.h>

#include "runtime/body/bvh.h"
#include "runtime/body/retarget.h"
#include "runtime/body/rig.h"
#include "runtime/core/data_path.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/avatar_evaluator.h"

namespace avatara::bench {

// A capture from the data path (`name`, e.g. "BVH/01_01.bvh") retargeted onto the avatar's rig.
inline Result<body::Retargeted> retargetedCapture(const model::Avatar& avatar, const std::string& name) {
  auto file = DataSearchPath::fromEnvironment().resolve(name, "/");
  auto maps = body::loadJointMaps(avatar.jointMaps());
  if (!file || !maps || !avatar.rig()) return Error{"the sample avatar's joint maps or rig, or " + name + ", are missing"};
  auto motion = body::readBvh(*file);
  if (!motion) return motion.error();
  return body::retarget(motion->skeleton, motion->toClip(), avatar.rig()->skeleton, *body::chooseJointMap(*maps, motion->skeleton));
}

// Times `state`'s iterations; skips with the reason when the walk, the joint maps or the rig
// are missing.
inline void timeWholeFrames(benchmark::State& state, const model::Avatar& avatar, const face::FaceModel& face) {
  auto clip = retargetedCapture(avatar, "BVH/01_01.bvh");
  if (!clip) {
    state.SkipWithError(clip.error().message.c_str());
    return;
  }
  const body::Rig& rig = *avatar.rig();
  face::FacePose pose = face.rig.neutral();
  for (std::size_t i = 0; i < pose.values.size(); ++i)
    pose.values[i] = face.rig.rotator(i) ? 0.5f * face.rig.rotator(i)->maxAngle : 0.5f;
  player::AvatarEvaluator evaluator(avatar, &face.rig);
  model::AvatarFrame frame = model::restFrame(avatar);
  std::vector<body::JointPose> local(rig.skeleton.size());
  std::vector<glm::mat4> joints(rig.skeleton.size());
  float t = 0.0f;
  for (auto _ : state) {
    clip->clip.sample(t, local);
    body::localToModel(rig.skeleton, local, joints);
    evaluator.evaluate(&pose, joints, frame);
    benchmark::DoNotOptimize(frame.meshes[0].positions.data());
    t = t > clip->clip.duration() ? 0.0f : t + 1.0f / 30.0f;
  }
}

}  // namespace avatara::bench
