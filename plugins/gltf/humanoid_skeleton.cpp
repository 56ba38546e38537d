#include "plugins/gltf/humanoid_skeleton.h"

#include <cmath>
#include <map>

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "runtime/body/rig.h"

namespace avatara::gltf {

namespace {

// Mixamo's names for the biped's joints without a side.
const std::map<std::string, std::string>& centralNames() {
  static const std::map<std::string, std::string> names = {
      {"pelvis", "Hips"}, {"spine_01", "Spine"}, {"spine_02", "Spine1"}, {"spine_03", "Spine2"},
      {"neck", "Neck"},   {"head", "Head"},      {"head_end", "HeadTop_End"}};
  return names;
}

// ... and for those with one, after "Left" or "Right".
const std::map<std::string, std::string>& sidedNames() {
  static const std::map<std::string, std::string> names = {
      {"clavicle", "Shoulder"}, {"upperarm", "Arm"}, {"forearm", "ForeArm"}, {"hand", "Hand"},
      {"thigh", "UpLeg"},       {"calf", "Leg"},     {"foot", "Foot"},       {"toes", "ToeBase"},
      {"toes_end", "Toe_End"}};
  return names;
}

const std::map<std::string, std::string>& fingerNames() {
  static const std::map<std::string, std::string> names = {
      {"thumb", "Thumb"}, {"index", "Index"}, {"middle", "Middle"}, {"ring", "Ring"}, {"pinky", "Pinky"}};
  return names;
}

// The rotation whose +Y is `along` and whose +Z is as near the avatar's forward (+z) as the
// bone allows; for a bone that runs forward itself (a toe), +Z is taken from up.
glm::quat alongBone(glm::vec3 along) {
  const glm::vec3 y = glm::normalize(along);
  glm::vec3 reference = std::fabs(y.z) > 0.7f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  if (y.z > 0.7f) reference = glm::vec3(0, -1, 0);  // a toe pointing forward: its +Z down, as Mixamo's
  const glm::vec3 z = glm::normalize(reference - glm::dot(reference, y) * y);
  const glm::vec3 x = glm::cross(y, z);
  return glm::quat_cast(glm::mat3(x, y, z));
}

}  // namespace

std::string humanoidName(const std::string& bipedName) {
  if (auto it = centralNames().find(bipedName); it != centralNames().end()) return it->second;
  std::string side, stem = bipedName;
  for (const auto& [suffix, name] : {std::pair{"_left", "Left"}, std::pair{"_right", "Right"}})
    if (stem.size() > std::string(suffix).size() && stem.ends_with(suffix)) {
      side = name;
      stem.resize(stem.size() - std::string(suffix).size());
    }
  if (side.empty()) return bipedName;
  if (auto it = sidedNames().find(stem); it != sidedNames().end()) return side + it->second;
  // Fingers: thumb_01 … thumb_03, thumb_end → LeftHandThumb1 … LeftHandThumb4.
  const auto underscore = stem.find('_');
  if (underscore == std::string::npos) return bipedName;
  const auto finger = fingerNames().find(stem.substr(0, underscore));
  if (finger == fingerNames().end()) return bipedName;
  const std::string segment = stem.substr(underscore + 1);
  const std::string number = segment == "end" ? "4" : segment == "01" ? "1" : segment == "02" ? "2" : segment == "03" ? "3" : "";
  if (number.empty()) return bipedName;
  return side + "Hand" + finger->second + number;
}

namespace {

// The shortest turn that takes direction `from` to `to` (both unit length).
glm::quat turnBetween(const glm::vec3& from, const glm::vec3& to) {
  const float d = glm::dot(from, to);
  if (d < -0.999999f) {
    const glm::vec3 axis = std::fabs(from.x) < 0.9f ? glm::cross(from, glm::vec3(1, 0, 0)) : glm::cross(from, glm::vec3(0, 1, 0));
    return glm::angleAxis(glm::pi<float>(), glm::normalize(axis));
  }
  const glm::vec3 c = glm::cross(from, to);
  return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

std::vector<glm::mat4> restModel(const body::Skeleton& skeleton) {
  std::vector<glm::mat4> model(skeleton.size());
  const auto rest = body::restPose(skeleton);
  body::localToModel(skeleton, rest, model);
  return model;
}

}  // namespace

std::vector<glm::mat4> tPose(const body::Rig& rig) {
  const body::Skeleton& skeleton = rig.skeleton;
  const std::vector<glm::mat4> rest = restModel(skeleton);
  std::map<std::string, std::size_t> byName;
  for (std::size_t j = 0; j < skeleton.size(); ++j) byName[humanoidName(skeleton.joints[j].name)] = j;
  // The joints turned, the child their bone runs to, and where it must point.
  struct Aim {
    const char* joint;
    const char* child;
    glm::vec3 direction;
  };
  const Aim aims[] = {
      {"LeftArm", "LeftForeArm", {1, 0, 0}},        {"LeftForeArm", "LeftHand", {1, 0, 0}},
      {"LeftHand", "LeftHandMiddle1", {1, 0, 0}},   {"RightArm", "RightForeArm", {-1, 0, 0}},
      {"RightForeArm", "RightHand", {-1, 0, 0}},    {"RightHand", "RightHandMiddle1", {-1, 0, 0}},
      {"LeftUpLeg", "LeftLeg", {0, -1, 0}},         {"LeftLeg", "LeftFoot", {0, -1, 0}},
      {"RightUpLeg", "RightLeg", {0, -1, 0}},       {"RightLeg", "RightFoot", {0, -1, 0}},
  };
  std::vector<glm::mat4> posed = rest;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const int parent = skeleton.joints[j].parent;
    // Carried by its parent as it was at rest.
    if (parent >= 0) posed[j] = posed[std::size_t(parent)] * glm::inverse(rest[std::size_t(parent)]) * rest[j];
    const std::string name = humanoidName(skeleton.joints[j].name);
    for (const Aim& aim : aims) {
      const auto child = byName.find(aim.child);
      if (name != aim.joint || child == byName.end()) continue;
      const glm::vec3 at(posed[j][3]);
      const glm::vec3 childAt(posed[j] * glm::inverse(rest[j]) * rest[child->second][3]);
      if (glm::distance(childAt, at) < 1e-6f) continue;
      const glm::quat turn = turnBetween(glm::normalize(childAt - at), aim.direction);
      posed[j] = glm::translate(glm::mat4(1.0f), at) * glm::mat4_cast(turn) * glm::translate(glm::mat4(1.0f), -at) * posed[j];
    }
  }
  return posed;
}

HumanoidSkeleton humanoidSkeleton(const body::Rig& rig, const std::optional<std::array<glm::vec3, 2>>& eyeCentres,
                                  std::size_t eyeParentJoint, std::span<const glm::mat4> pose) {
  const body::Skeleton& skeleton = rig.skeleton;
  const std::vector<glm::mat4> model = pose.size() == skeleton.size() ? std::vector<glm::mat4>(pose.begin(), pose.end()) : restModel(skeleton);

  std::vector<std::vector<std::size_t>> children(skeleton.size());
  std::vector<std::size_t> descendants(skeleton.size(), 0);
  for (std::size_t j = 0; j < skeleton.size(); ++j)
    if (skeleton.joints[j].parent >= 0) children[std::size_t(skeleton.joints[j].parent)].push_back(j);
  for (std::size_t j = skeleton.size(); j-- > 0;)
    if (skeleton.joints[j].parent >= 0) descendants[std::size_t(skeleton.joints[j].parent)] += 1 + descendants[j];

  const auto position = [&](std::size_t j) { return glm::vec3(glm::column(model[j], 3)); };
  // The child a joint's bone runs to: on the midline if the joint is (the spine goes on to the
  // neck, not to a clavicle), then the longest chain, then the one nearest the children's
  // middle (a hand's middle finger).
  const auto boneChild = [&](std::size_t j) -> std::optional<std::size_t> {
    const auto& kids = children[j];
    if (kids.empty()) return std::nullopt;
    glm::vec3 middle(0.0f);
    for (std::size_t k : kids) middle += position(k);
    middle /= float(kids.size());
    const bool central = std::fabs(position(j).x) < 0.01f;
    std::optional<std::size_t> best;
    auto rank = [&](std::size_t k) {
      const bool onMidline = central && std::fabs(position(k).x) < 0.01f;
      return std::tuple(onMidline, descendants[k], -glm::distance(position(k), middle));
    };
    for (std::size_t k : kids)
      if (glm::distance(position(k), position(j)) > 1e-6f && (!best || rank(k) > rank(*best))) best = k;
    return best;
  };

  HumanoidSkeleton out;
  out.fromRig.resize(skeleton.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    HumanoidJoint joint;
    joint.name = humanoidName(skeleton.joints[j].name);
    joint.parent = skeleton.joints[j].parent >= 0 ? int(out.fromRig[std::size_t(skeleton.joints[j].parent)]) : -1;
    joint.position = position(j);
    joint.rigJoint = j;
    if (auto child = boneChild(j)) joint.orientation = alongBone(position(*child) - joint.position);
    else if (joint.parent >= 0) joint.orientation = out.joints[std::size_t(joint.parent)].orientation;
    out.fromRig[j] = out.joints.size();
    out.joints.push_back(std::move(joint));
  }
  if (eyeCentres && eyeParentJoint < skeleton.size()) {
    const std::size_t parent = out.fromRig[eyeParentJoint];
    for (int eye = 0; eye < 2; ++eye) {
      HumanoidJoint joint;
      joint.name = eye == 0 ? "RightEye" : "LeftEye";
      joint.parent = int(parent);
      joint.position = (*eyeCentres)[std::size_t(eye)];
      // Looking ahead along +Z with +Y up, as the head is: a gaze turn is a plain yaw and pitch.
      joint.orientation = glm::quat(1, 0, 0, 0);
      out.eyes[std::size_t(eye)] = out.joints.size();
      out.joints.push_back(std::move(joint));
    }
  }
  return out;
}

std::vector<LocalTransform> restLocals(const HumanoidSkeleton& skeleton, float metresPerUnit) {
  std::vector<LocalTransform> locals;
  locals.reserve(skeleton.joints.size());
  for (const HumanoidJoint& j : skeleton.joints) {
    LocalTransform local{j.position * metresPerUnit, j.orientation};
    if (j.parent >= 0) {
      const HumanoidJoint& p = skeleton.joints[std::size_t(j.parent)];
      const glm::quat back = glm::inverse(p.orientation);
      local.translation = back * ((j.position - p.position) * metresPerUnit);
      local.rotation = back * j.orientation;
    }
    local.rotation = glm::normalize(local.rotation);
    locals.push_back(local);
  }
  return locals;
}

}  // namespace avatara::gltf
