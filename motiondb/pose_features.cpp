#include "motiondb/pose_features.h"

#include <cmath>

#include <glm/mat4x4.hpp>

#include "runtime/motion/point_cloud.h"

namespace avatara::motiondb {

namespace {

constexpr const char* kFeatureJoints[] = {"head", "hand_left", "hand_right", "forearm_left", "forearm_right", "foot_left", "foot_right"};
constexpr std::size_t kJoints = std::size(kFeatureJoints);
// Velocities are scaled to the distance moved in this long, so they weigh like positions.
constexpr float kVelocitySeconds = 0.2f;

}  // namespace

std::vector<float> poseFeatures(const body::Skeleton& skeleton, const body::Clip& clip) {
  std::vector<std::size_t> joints;
  for (const char* name : kFeatureJoints)
    if (auto j = skeleton.find(name)) joints.push_back(*j);
  if (joints.size() != kJoints) {
    // Another skeleton: the first pose joints stand in.
    joints = motion::poseJoints(skeleton);
    joints.resize(kJoints, joints.empty() ? 0 : joints.back());
  }
  std::size_t root = 0;
  for (std::size_t j = 0; j < skeleton.size(); ++j)
    if (skeleton.joints[j].parent < 0) {
      root = j;
      break;
    }
  const std::size_t frames = clip.frameCount();
  std::vector<float> out(frames * kFeatureDimensions, 0.0f);
  std::vector<glm::mat4> model(skeleton.size());
  std::vector<glm::vec3> local(frames * kJoints);
  for (std::size_t f = 0; f < frames; ++f) {
    body::localToModel(skeleton, clip.frame(f), model);
    const glm::vec3 origin(model[root][3]);
    const glm::vec3 forward = glm::mat3(model[root]) * glm::vec3(0, 0, 1);
    const float heading = std::atan2(forward.x, forward.z);
    const motion::FloorTransform toLocal{-heading, 0, 0};
    for (std::size_t k = 0; k < kJoints; ++k) {
      const glm::vec3 p = glm::vec3(model[joints[k]][3]) - glm::vec3(origin.x, 0, origin.z);
      local[f * kJoints + k] = toLocal.apply(p);
    }
  }
  for (std::size_t f = 0; f < frames; ++f) {
    float* v = out.data() + f * kFeatureDimensions;
    for (std::size_t k = 0; k < kJoints; ++k) {
      const glm::vec3 p = local[f * kJoints + k];
      v[3 * k] = p.x, v[3 * k + 1] = p.y, v[3 * k + 2] = p.z;
    }
    const std::size_t a = f > 0 ? f - 1 : f, b = f + 1 < frames ? f + 1 : f;
    const float scale = b > a ? kVelocitySeconds / (float(b - a) * clip.frameTime) : 0.0f;
    for (std::size_t h = 0; h < 2; ++h) {
      const glm::vec3 d = (local[b * kJoints + 1 + h] - local[a * kJoints + 1 + h]) * scale;
      v[3 * kJoints + 3 * h] = d.x, v[3 * kJoints + 3 * h + 1] = d.y, v[3 * kJoints + 3 * h + 2] = d.z;
    }
  }
  return out;
}

}  // namespace avatara::motiondb
