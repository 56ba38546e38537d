#include "runtime/body/keyframe_clip.h"

#include "runtime/body/finger_fit.h"
#include "runtime/core/limits.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "runtime/core/xml_file.h"

namespace avatara::body {

namespace {

// Per key: Euler angles (degrees; applied y, then z, then x about the parent's axes, which at
// rest are the world's: y twists a hanging limb, z swings it sideways, x forward), a finger's
// flexion toward the palm (degrees, about the axis across the palm) and a root shift, per joint.
struct Key {
  float time = 0;
  std::vector<glm::vec3> angles;
  std::vector<float> flex;
  std::vector<glm::vec3> shift;
};

// Catmull–Rom tangent at key i for non-uniform key times; zero at the ends.
template <typename Get>
auto tangent(const std::vector<Key>& keys, std::size_t i, Get get) -> decltype(get(keys[i])) {
  using Value = decltype(get(keys[i]));
  if (i == 0 || i + 1 >= keys.size()) return Value(0.0f);
  return (get(keys[i + 1]) - get(keys[i - 1])) / (keys[i + 1].time - keys[i - 1].time);
}

template <typename Get>
auto hermite(const std::vector<Key>& keys, std::size_t i, float t, Get get) -> decltype(get(keys[i])) {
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

// Each joint's flexion axis in its own frame, where it is below a hand (a joint four or more
// fingers leave); elsewhere zero. A finger flexes about the axis across the palm, perpendicular
// to the bone and to the vertical in the rest pose: the biped template lays its fingers out that
// way (biped.xml's `lateral`, toward the thumb), for hands whose palms face in and down, and a
// positive angle carries the fingertip down off the back of the hand, into the palm, on either
// side. The thumb (body::findThumb: the chain whose knuckle stands off from the others') is
// turned about 90° from the fingers, its pad toward them: it flexes across the palm, its tip
// carried toward a point over the palm's centre, so that it folds over curled fingers rather
// than swinging off beside the index.
std::vector<glm::vec3> flexionAxes(const Skeleton& skeleton) {
  std::vector<glm::mat4> rest(skeleton.size());
  const std::vector<JointPose> pose = restPose(skeleton);
  localToModel(skeleton, pose, rest);
  std::vector<glm::vec3> at(skeleton.size());  // the rest pose's joint positions
  for (std::size_t j = 0; j < skeleton.size(); ++j) at[j] = glm::vec3(rest[j][3]);
  std::vector<int> firstChild(skeleton.size(), -1);
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const int p = skeleton.joints[j].parent;
    if (p >= 0 && firstChild[std::size_t(p)] < 0) firstChild[std::size_t(p)] = int(j);
  }
  const auto inLocal = [&](std::size_t j, const glm::vec3& world) {
    return glm::normalize(glm::inverse(glm::mat3(rest[j])) * glm::normalize(world));
  };
  const auto fingerAxis = [&](const glm::vec3& bone) {  // zero for a vertical bone: it has no "down"
    const glm::vec3 across = glm::cross(glm::vec3(0, 1, 0), bone);
    return glm::length(across) < 1e-3f * glm::length(bone) ? glm::vec3(0.0f) : glm::normalize(across);
  };
  std::vector<glm::vec3> axes(skeleton.size(), glm::vec3(0.0f));
  for (std::size_t hand = 0; hand < skeleton.size(); ++hand) {
    if (!isHand(skeleton, hand)) continue;
    std::vector<std::vector<std::size_t>> chains;  // each finger's joints, from its first out
    for (std::size_t j = 0; j < skeleton.size(); ++j)
      if (skeleton.joints[j].parent == int(hand) && firstChild[j] >= 0) {
        chains.emplace_back();
        for (int k = int(j); k >= 0; k = firstChild[std::size_t(k)]) chains.back().push_back(std::size_t(k));
      }
    if (chains.size() < 2) continue;
    // The thumb leaves the hand apart from the fingers, whose knuckles lie in a row. A hand
    // without one (fewer than three chains) flexes every chain as a finger.
    const int thumb = findThumb(chains, at);
    bool palm = false;
    glm::vec3 palmCentre(0.0f), thumbTip(0.0f);
    if (thumb >= 0) {
      // The palm: its centre, and its normal on the side the fingers flex to. Its width runs
      // from the finger beside the thumb to the one farthest from it.
      const glm::vec3 thumbBase = at[chains[std::size_t(thumb)][0]];
      std::vector<std::size_t> fingers;  // their knuckles
      for (std::size_t c = 0; c < chains.size(); ++c)
        if (int(c) != thumb) fingers.push_back(chains[c][0]);
      const auto fromThumb = [&](std::size_t a, std::size_t b) { return glm::distance(at[a], thumbBase) < glm::distance(at[b], thumbBase); };
      const std::size_t first = *std::min_element(fingers.begin(), fingers.end(), fromThumb);
      const std::size_t last = *std::max_element(fingers.begin(), fingers.end(), fromThumb);
      glm::vec3 flexing(0.0f), knuckles(0.0f);
      for (std::size_t b : fingers) {
        const glm::vec3 bone = glm::normalize(at[std::size_t(firstChild[b])] - at[b]);
        flexing += glm::cross(fingerAxis(bone), bone);
        knuckles += at[b] / float(fingers.size());
      }
      const glm::vec3 length = knuckles - at[hand];
      glm::vec3 normal = glm::cross(length, at[first] - at[last]);
      palm = glm::length(normal) > 1e-9f;
      if (palm) normal = glm::normalize(normal) * (glm::dot(normal, flexing) < 0.0f ? -1.0f : 1.0f);
      // Where the thumb folds to: over the palm's centre, a quarter of its length off it.
      palmCentre = 0.5f * (at[hand] + knuckles) + 0.25f * glm::length(length) * normal;
      thumbTip = at[chains[std::size_t(thumb)].back()];
    }
    for (std::size_t c = 0; c < chains.size(); ++c)
      for (std::size_t k = 0; k + 1 < chains[c].size(); ++k) {
        const std::size_t j = chains[c][k];
        const glm::vec3 bone = at[chains[c][k + 1]] - at[j];
        if (glm::length(bone) < 1e-6f) continue;
        if (int(c) != thumb || !palm) {
          if (const glm::vec3 a = fingerAxis(bone); a != glm::vec3(0.0f)) axes[j] = inLocal(j, a);
          continue;
        }
        // The thumb: a positive turn carries its tip toward the palm's centre.
        const glm::vec3 turn = glm::cross(thumbTip - at[j], palmCentre - at[j]);
        if (glm::length(turn) > 1e-9f) axes[j] = inLocal(j, turn);
      }
  }
  return axes;
}

// Joint angles, flexions and shifts from <joint> children of `node`, added onto theirs.
Status readJoints(const XmlFile& xml, const pugi::xml_node& node, const Skeleton& skeleton,
                  const std::vector<glm::vec3>& flexionAxis, std::vector<glm::vec3>& angles, std::vector<float>& flex,
                  std::vector<glm::vec3>& shift) {
  for (pugi::xml_node j : node.children("joint")) {
    AVATARA_CHECK(xml.allowAttributes(j, {"name", "rotate", "flex", "translate"}));
    AVATARA_TRY(jointName, xml.text(j, "name"));
    const auto index = skeleton.find(jointName);
    if (!index) return xml.error(j, "no joint '" + jointName + "' in the skeleton (see samples/skeletons/biped.xml)");
    AVATARA_TRY(rotate, xml.vec3(j, "rotate", glm::vec3(0)));
    AVATARA_TRY(translate, xml.vec3(j, "translate", glm::vec3(0)));
    if (skeleton.joints[*index].parent >= 0 && translate != glm::vec3(0)) return xml.error(j, "only a root joint may be translated");
    AVATARA_TRY(bend, xml.number(j, "flex", -180.0, 180.0, 0.0f));
    if (bend != 0.0f && flexionAxis[*index] == glm::vec3(0.0f))
      return xml.error(j, "flex bends a finger or the thumb toward the palm; '" + jointName +
                              "' is not a finger joint with a bone below a hand (use rotate)");
    angles[*index] += rotate;
    flex[*index] += bend;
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
  const std::vector<glm::vec3> flexionAxis = flexionAxes(skeleton);
  std::vector<glm::vec3> baseAngles(skeleton.size(), glm::vec3(0)), baseShift(skeleton.size(), glm::vec3(0));
  std::vector<float> baseFlex(skeleton.size(), 0.0f);
  if (root.attribute("base")) {
    const std::filesystem::path basePath = file.parent_path() / root.attribute("base").value();
    AVATARA_TRY(base, XmlFile::load(basePath));
    if (std::string_view(base.root().name()) != "pose") return base.error(base.root(), "the root element must be <pose>");
    AVATARA_CHECK(base.allowAttributes(base.root(), {"version", "name"}));
    AVATARA_CHECK(base.allowChildren(base.root(), {"joint"}));
    AVATARA_CHECK(readJoints(base, base.root(), skeleton, flexionAxis, baseAngles, baseFlex, baseShift));
  }

  std::vector<Key> keys;
  for (pugi::xml_node k : root.children("key")) {
    AVATARA_CHECK(xml.allowAttributes(k, {"time"}));
    AVATARA_CHECK(xml.allowChildren(k, {"joint"}));
    // Within an hour: the clip is sampled to its last key, frame by frame.
    AVATARA_TRY(time, xml.number(k, "time", 0.0, limits::kMaxPerformanceSeconds));
    if (!keys.empty() && time <= keys.back().time) return xml.error(k, "key times must increase");
    Key key{time, baseAngles, baseFlex, baseShift};
    AVATARA_CHECK(readJoints(xml, k, skeleton, flexionAxis, key.angles, key.flex, key.shift));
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
      if (flexionAxis[j] != glm::vec3(0.0f)) {
        const float bend = hermite(keys, segment, t, [j](const Key& k) { return k.flex[j]; });
        pose.rotation = pose.rotation * glm::angleAxis(glm::radians(bend), flexionAxis[j]);
      }
    }
  }
  return out;
}

}  // namespace avatara::body
