#include "runtime/body/keyframe_clip.h"

#include "runtime/core/limits.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "runtime/core/xml_file.h"

namespace avatara::body {

namespace {

// Per key: Euler angles (degrees; applied y, then z, then x about the parent's axes, which at
// rest are the world's: y twists a hanging limb, z swings it sideways, x forward) and a root
// shift, per joint.
struct Key {
  float time = 0;
  std::vector<glm::vec3> angles;
  std::vector<glm::vec3> shift;
};

// Catmull–Rom tangent at key i for non-uniform key times; zero at the ends.
template <typename Get>
glm::vec3 tangent(const std::vector<Key>& keys, std::size_t i, Get get) {
  if (i == 0 || i + 1 >= keys.size()) return glm::vec3(0.0f);
  return (get(keys[i + 1]) - get(keys[i - 1])) / (keys[i + 1].time - keys[i - 1].time);
}

template <typename Get>
glm::vec3 hermite(const std::vector<Key>& keys, std::size_t i, float t, Get get) {
  const Key &a = keys[i], &b = keys[i + 1];
  const float h = b.time - a.time;
  const float u = (t - a.time) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * get(a) + (u3 - 2 * u2 + u) * h * tangent(keys, i, get) +
         (-2 * u3 + 3 * u2) * get(b) + (u3 - u2) * h * tangent(keys, i + 1, get);
}

glm::quat fromEuler(const glm::vec3& degrees) {
  const glm::vec3 r = glm::radians(degrees);
  return glm::angleAxis(r.x, glm::vec3(1, 0, 0)) * glm::angleAxis(r.z, glm::vec3(0, 0, 1)) *
         glm::angleAxis(r.y, glm::vec3(0, 1, 0));
}

// Joint angles and shifts from <joint> children of `node`, added onto `angles` and `shift`.
Status readJoints(const XmlFile& xml, const pugi::xml_node& node, const Skeleton& skeleton, std::vector<glm::vec3>& angles,
                  std::vector<glm::vec3>& shift) {
  for (pugi::xml_node j : node.children("joint")) {
    AVATARA_CHECK(xml.allowAttributes(j, {"name", "rotate", "translate"}));
    AVATARA_TRY(jointName, xml.text(j, "name"));
    const auto index = skeleton.find(jointName);
    if (!index) return xml.error(j, "no joint '" + jointName + "' in the skeleton (see samples/skeletons/biped.xml)");
    AVATARA_TRY(rotate, xml.vec3(j, "rotate", glm::vec3(0)));
    AVATARA_TRY(translate, xml.vec3(j, "translate", glm::vec3(0)));
    if (skeleton.joints[*index].parent >= 0 && translate != glm::vec3(0)) return xml.error(j, "only a root joint may be translated");
    angles[*index] += rotate;
    shift[*index] += translate;
  }
  return success();
}

}  // namespace

Result<KeyframedClip> loadKeyframedClip(const std::filesystem::path& file, const Skeleton& skeleton, float framesPerSecond) {
  AVATARA_TRY(xml, XmlFile::load(file));
  const pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "gesture-clip") return xml.error(root, "the root element must be <gesture-clip>");
  AVATARA_CHECK(xml.allowAttributes(root, {"version", "name", "function", "type", "intensity", "description", "base"}));
  AVATARA_CHECK(xml.allowChildren(root, {"phases", "key"}));
  KeyframedClip out;
  AVATARA_TRY(name, xml.text(root, "name"));
  AVATARA_TRY(function, xml.text(root, "function"));
  AVATARA_TRY(intensity, xml.number(root, "intensity", 1.0f));
  out.clip.name = name;
  out.function = function;
  out.gestureType = xml.text(root, "type", "");
  out.description = xml.text(root, "description", "");
  if (intensity < 0.0f || intensity > 1.0f) return xml.error(root, "intensity must be within 0..1");
  out.intensity = intensity;

  // Keys are written relative to a base pose (the standing pose gestures start and end in).
  std::vector<glm::vec3> baseAngles(skeleton.size(), glm::vec3(0)), baseShift(skeleton.size(), glm::vec3(0));
  if (root.attribute("base")) {
    const std::filesystem::path basePath = file.parent_path() / root.attribute("base").value();
    AVATARA_TRY(base, XmlFile::load(basePath));
    if (std::string_view(base.root().name()) != "pose") return base.error(base.root(), "the root element must be <pose>");
    AVATARA_CHECK(base.allowAttributes(base.root(), {"version", "name"}));
    AVATARA_CHECK(base.allowChildren(base.root(), {"joint"}));
    AVATARA_CHECK(readJoints(base, base.root(), skeleton, baseAngles, baseShift));
  }

  std::vector<Key> keys;
  for (pugi::xml_node k : root.children("key")) {
    AVATARA_CHECK(xml.allowAttributes(k, {"time"}));
    AVATARA_CHECK(xml.allowChildren(k, {"joint"}));
    // Within an hour: the clip is sampled to its last key, frame by frame.
    AVATARA_TRY(time, xml.number(k, "time", 0.0, limits::kMaxPerformanceSeconds));
    if (!keys.empty() && time <= keys.back().time) return xml.error(k, "key times must increase");
    Key key{time, baseAngles, baseShift};
    AVATARA_CHECK(readJoints(xml, k, skeleton, key.angles, key.shift));
    keys.push_back(std::move(key));
  }
  if (keys.size() < 2) return xml.error(root, "a gesture clip needs at least two <key> poses");
  if (keys.front().time != 0.0f) return xml.error(root.child("key"), "the first key must be at time 0");
  const float duration = keys.back().time;

  out.phases["start"] = 0.0f;
  out.phases["end"] = duration;
  if (pugi::xml_node phases = root.child("phases")) {
    AVATARA_CHECK(xml.allowAttributes(phases, {"ready", "strokeStart", "stroke", "strokeEnd", "relax"}));
    float previous = 0.0f;
    for (const char* sync : kSyncPoints) {
      if (!phases.attribute(sync)) continue;
      AVATARA_TRY(at, xml.number(phases, sync));
      if (at < previous || at > duration)
        return xml.error(phases, std::string("sync point '") + sync + "' must come after the ones before it and within the clip");
      out.phases[sync] = previous = at;
    }
  }

  Clip& clip = out.clip;
  clip.frameTime = 1.0f / framesPerSecond;
  clip.jointCount = skeleton.size();
  // Enough frames to reach the last key; the last frame holds it.
  const std::size_t frames = std::size_t(std::ceil(duration * framesPerSecond - 1e-4f)) + 1;
  clip.poses.resize(frames * skeleton.size());
  std::size_t segment = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const float t = std::min(float(f) / framesPerSecond, duration);
    while (segment + 2 < keys.size() && t > keys[segment + 1].time) ++segment;
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      const glm::vec3 angles = hermite(keys, segment, t, [j](const Key& k) { return k.angles[j]; });
      const glm::vec3 shift = hermite(keys, segment, t, [j](const Key& k) { return k.shift[j]; });
      JointPose& pose = clip.poses[f * skeleton.size() + j];
      pose.translation = skeleton.joints[j].offset + shift;
      pose.rotation = skeleton.joints[j].restRotation * fromEuler(angles);
    }
  }
  return out;
}

}  // namespace avatara::body
