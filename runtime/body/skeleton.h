// A skeleton: joints in an order where every parent comes before its children, each with its
// rest offset from the parent (the bone) and rest rotation. Poses are local to the parent;
// forward kinematics turns them into model-space transforms.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace avatara::body {

struct Joint {
  std::string name;
  int parent = -1;                 // index of the parent joint, −1 for a root
  glm::vec3 offset{0.0f};          // rest translation in the parent's frame
  glm::quat restRotation{1, 0, 0, 0};
  bool endSite = false;            // a BVH "End Site": a bone's tip, no channels
};

struct Skeleton {
  std::vector<Joint> joints;

  std::size_t size() const { return joints.size(); }
  std::optional<std::size_t> find(const std::string& name) const;
};

// A joint's local transform: translation then rotation (T · R), as BVH and most runtimes do.
struct JointPose {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1, 0, 0, 0};
};

// The rest pose: every joint at its offset with its rest rotation.
std::vector<JointPose> restPose(const Skeleton& skeleton);

// Whether joint j is a hand: four or more fingers leave it (the biped's hands; no other joint
// of a humanoid has so many children).
bool isHand(const Skeleton& skeleton, std::size_t j);

// Forward kinematics: model[i] = model[parent] · T(local[i].translation) · R(local[i].rotation).
void localToModel(const Skeleton& skeleton, std::span<const JointPose> local, std::span<glm::mat4> model);

}  // namespace avatara::body
