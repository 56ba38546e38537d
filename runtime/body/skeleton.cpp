#include "runtime/body/skeleton.h"

#include <glm/gtc/matrix_transform.hpp>

namespace avatara::body {

std::optional<std::size_t> Skeleton::find(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return i;
  return std::nullopt;
}

std::vector<JointPose> restPose(const Skeleton& skeleton) {
  std::vector<JointPose> pose(skeleton.size());
  for (std::size_t i = 0; i < pose.size(); ++i) pose[i] = {skeleton.joints[i].offset, skeleton.joints[i].restRotation};
  return pose;
}

bool isHand(const Skeleton& skeleton, std::size_t j) {
  int fingers = 0;
  for (const Joint& c : skeleton.joints) fingers += c.parent == int(j);
  return fingers >= 4;
}

void localToModel(const Skeleton& skeleton, std::span<const JointPose> local, std::span<glm::mat4> model) {
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    glm::mat4 m = glm::mat4_cast(local[i].rotation);
    m[3] = glm::vec4(local[i].translation, 1.0f);
    const int parent = skeleton.joints[i].parent;
    model[i] = parent < 0 ? m : model[std::size_t(parent)] * m;
  }
}

}  // namespace avatara::body
