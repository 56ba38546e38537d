#include "runtime/body/retarget.h"

#include <algorithm>
#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "runtime/core/xml_file.h"

namespace avatara::body {

namespace {

// The lowest joint below the root, measured in the rest pose: the leg's length.
float legLength(const std::vector<glm::vec3>& world) {
  float lowest = world[0].y;
  for (const glm::vec3& p : world) lowest = std::min(lowest, p.y);
  return world[0].y - lowest;
}

std::vector<std::vector<std::size_t>> childrenOf(const Skeleton& skeleton) {
  std::vector<std::vector<std::size_t>> children(skeleton.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j)
    if (skeleton.joints[j].parent >= 0) children[std::size_t(skeleton.joints[j].parent)].push_back(j);
  return children;
}

}  // namespace

std::vector<glm::vec3> restWorldPositions(const Skeleton& skeleton) {
  std::vector<glm::mat4> model(skeleton.size());
  const auto rest = restPose(skeleton);
  localToModel(skeleton, rest, model);
  std::vector<glm::vec3> out;
  for (const auto& m : model) out.emplace_back(m[3]);
  return out;
}

namespace {
Result<std::vector<JointMap>> readJointMaps(const XmlFile& xml);
}

Result<std::vector<JointMap>> loadJointMaps(const std::filesystem::path& file) {
  AVATARA_TRY(xml, XmlFile::load(file));
  return readJointMaps(xml);
}

Result<std::vector<JointMap>> parseJointMaps(std::string text, const std::string& nameForErrors) {
  AVATARA_TRY(xml, XmlFile::parse(std::move(text), nameForErrors));
  return readJointMaps(xml);
}

namespace {
Result<std::vector<JointMap>> readJointMaps(const XmlFile& xml) {
  if (std::string_view(xml.root().name()) != "joint-maps") return xml.error(xml.root(), "the root element must be <joint-maps>");
  AVATARA_CHECK(xml.allowAttributes(xml.root(), {"version"}));
  AVATARA_CHECK(xml.allowChildren(xml.root(), {"map"}));
  std::vector<JointMap> maps;
  for (pugi::xml_node node : xml.root().children("map")) {
    AVATARA_CHECK(xml.allowAttributes(node, {"name"}));
    AVATARA_CHECK(xml.allowChildren(node, {"joint"}));
    JointMap map;
    AVATARA_TRY(name, xml.text(node, "name"));
    map.name = name;
    for (pugi::xml_node j : node.children("joint")) {
      AVATARA_CHECK(xml.allowAttributes(j, {"from", "to"}));
      AVATARA_TRY(from, xml.text(j, "from"));
      AVATARA_TRY(to, xml.text(j, "to"));
      map.joints.emplace_back(from, to);
    }
    maps.push_back(std::move(map));
  }
  return maps;
}
}  // namespace

const JointMap* chooseJointMap(const std::vector<JointMap>& maps, const Skeleton& source) {
  const JointMap* best = nullptr;
  std::size_t bestCount = 2;
  for (const JointMap& map : maps) {
    std::size_t count = 0;
    for (const auto& [from, to] : map.joints) count += source.find(from).has_value();
    if (count > bestCount) {
      bestCount = count;
      best = &map;
    }
  }
  return best;
}

Result<Retargeted> retarget(const Skeleton& source, const Clip& clip, const Skeleton& target, const JointMap& map,
                            const RetargetOptions& options) {
  if (clip.jointCount != source.size()) return Error{"the clip does not belong to the source skeleton"};
  // Target joint → source joint.
  std::vector<std::optional<std::size_t>> from(target.size());
  std::size_t mapped = 0;
  for (const auto& [s, t] : map.joints) {
    const auto si = source.find(s), ti = target.find(t);
    if (si && ti && !from[*ti]) {
      from[*ti] = *si;
      ++mapped;
    }
  }
  if (!from[0]) return Error{"the joint map '" + map.name + "' does not map the target's root '" + target.joints[0].name + "'"};

  const auto sourceRest = restWorldPositions(source), targetRest = restWorldPositions(target);
  const auto targetChildren = childrenOf(target);

  // Rest alignment per mapped joint: the turn taking the target's bone onto the source's bone,
  // bones pointing from a joint to its first mapped child. A joint with no mapped child keeps
  // its parent's alignment, so the hand stays in line with the forearm.
  std::vector<glm::quat> align(target.size(), glm::quat(1, 0, 0, 0));
  for (std::size_t t = 0; t < target.size(); ++t) {
    const int parent = target.joints[t].parent;
    if (parent >= 0) align[t] = align[std::size_t(parent)];
    if (!from[t]) continue;
    // A clavicle rests where the mesh's shoulders are, a capture's where its skeleton's
    // convention put it (CMU's lie level): the difference is anatomy, not a pose to copy —
    // copied, it lifts the avatar's shoulders to its ears. Only its motion from rest carries.
    if (target.joints[t].name.starts_with("clavicle_")) continue;
    for (std::size_t c : targetChildren[t]) {
      if (!from[c]) continue;
      const glm::vec3 dt = targetRest[c] - targetRest[t], ds = sourceRest[*from[c]] - sourceRest[*from[t]];
      if (glm::length(dt) > 1e-6f && glm::length(ds) > 1e-6f) align[t] = glm::rotation(glm::normalize(dt), glm::normalize(ds));
      break;
    }
  }

  Retargeted out;
  out.mappedJoints = mapped;
  const float sourceLeg = legLength(sourceRest), targetLeg = legLength(targetRest);
  out.scale = options.scale ? *options.scale : sourceLeg > 0.0f ? targetLeg / sourceLeg : 1.0f;
  out.clip.name = clip.name;
  out.clip.frameTime = clip.frameTime;
  out.clip.jointCount = target.size();
  out.clip.poses.resize(clip.frameCount() * target.size());

  // The source's own rest orientation in world space: motion is measured from it, so sources
  // whose joints rest rotated (FBX, glTF) retarget like BVH, whose rest rotations are identity.
  std::vector<glm::quat> sourceRestWorld(source.size());
  for (std::size_t s = 0; s < source.size(); ++s) {
    const int parent = source.joints[s].parent;
    sourceRestWorld[s] = (parent < 0 ? glm::quat(1, 0, 0, 0) : sourceRestWorld[std::size_t(parent)]) * source.joints[s].restRotation;
  }
  std::vector<glm::quat> sourceWorld(source.size()), targetWorld(target.size());
  // The root travels as the source joint mapped to it moves in the world: its parents (a
  // "joint_Root" above the hips) carry it too.
  std::vector<glm::mat4> sourceModel(source.size());
  auto rootAt = [&](std::size_t f) {
    localToModel(source, clip.frame(f), sourceModel);
    return glm::vec3(sourceModel[*from[0]][3]);
  };
  const glm::vec3 start = clip.frameCount() ? rootAt(0) : glm::vec3(0.0f);
  // The floor the capture stands on: its lowest joint in the first frame (a file whose root has
  // no position channels holds its hips at 0, the feet below).
  float floor = 0.0f;
  if (clip.frameCount()) {
    floor = sourceModel[0][3].y;
    for (const glm::mat4& m : sourceModel) floor = std::min(floor, m[3].y);
  }
  // The heading the capture starts with: where it faces (or the root's rest forward, +z,
  // points), on the floor.
  glm::quat heading(1, 0, 0, 0);
  if (options.faceForward && clip.frameCount()) {
    glm::vec3 forward = options.forward ? *options.forward
                                        : clip.frame(0)[*from[0]].rotation * glm::inverse(source.joints[*from[0]].restRotation) *
                                              glm::vec3(0, 0, 1);
    forward.y = 0.0f;
    if (glm::length(forward) > 1e-3f) heading = glm::rotation(glm::normalize(forward), glm::vec3(0, 0, 1));
  }
  for (std::size_t f = 0; f < clip.frameCount(); ++f) {
    const auto poses = clip.frame(f);
    for (std::size_t s = 0; s < source.size(); ++s) {
      const int parent = source.joints[s].parent;
      sourceWorld[s] = (parent < 0 ? glm::quat(1, 0, 0, 0) : sourceWorld[std::size_t(parent)]) * poses[s].rotation;
    }
    JointPose* targetPoses = out.clip.poses.data() + f * target.size();
    for (std::size_t t = 0; t < target.size(); ++t) {
      const int parent = target.joints[t].parent;
      const glm::quat parentWorld = parent < 0 ? glm::quat(1, 0, 0, 0) : targetWorld[std::size_t(parent)];
      targetWorld[t] = from[t] ? glm::normalize(heading * sourceWorld[*from[t]] * glm::inverse(sourceRestWorld[*from[t]]) * align[t])
                               : parentWorld;
      targetPoses[t].rotation = glm::normalize(glm::inverse(parentWorld) * targetWorld[t]);
      targetPoses[t].translation = target.joints[t].offset;
    }
    // The root travels as the source's root, scaled by the legs; it starts where the target
    // stands, at the height above the floor the scaled capture puts it.
    const glm::vec3 travelled = heading * (rootAt(f) - start) * out.scale;
    const glm::vec3 rest = target.joints[0].offset;
    targetPoses[0].translation = glm::vec3(rest.x + travelled.x, (start.y - floor) * out.scale + travelled.y, rest.z + travelled.z);
  }
  return out;
}

}  // namespace avatara::body
