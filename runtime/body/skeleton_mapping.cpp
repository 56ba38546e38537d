#include "runtime/body/skeleton_mapping.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <glm/geometric.hpp>
#include <glm/gtx/quaternion.hpp>

#include "runtime/core/text.h"

namespace avatara::body {

namespace {

constexpr const char* kSides[2] = {"left", "right"};

// The limbs a body needs, as the biped names their joints.
const std::vector<std::string>& essentialJoints() {
  static const std::vector<std::string> joints = {
      "pelvis",    "head",      "upperarm_left",  "forearm_left",  "hand_left",  "upperarm_right", "forearm_right",
      "hand_right", "thigh_left", "calf_left",      "foot_left",     "thigh_right", "calf_right",    "foot_right"};
  return joints;
}

std::string limbOf(const std::string& target) {
  if (target == "pelvis") return "pelvis";
  if (target == "head") return "spine to the head";
  const std::string side = target.ends_with("_left") ? "left" : "right";
  if (target.starts_with("thigh") || target.starts_with("calf") || target.starts_with("foot")) return side + " leg";
  return side + " arm";
}

// Words of a joint's name: at separators and where lowercase turns uppercase ("LeftUpLeg" →
// left, up, leg; "UpperArm_L" → upper, arm, l; "lShldr" → l, shldr).
std::vector<std::string> words(const std::string& name) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(toLower(word));
    word.clear();
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!std::isalnum(static_cast<unsigned char>(c))) {
      flush();
      continue;
    }
    if (std::isupper(static_cast<unsigned char>(c)) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1]))) flush();
    word += c;
  }
  flush();
  return out;
}

// The side a name says, if it says one: "Left…", "…_L", "L_…", "lShldr", "rcollar".
std::optional<int> sideOfName(const std::string& name) {
  static const std::vector<std::string> parts = {"collar", "shoulder", "shldr", "uparm", "arm", "elbow", "forearm", "hand",
                                                 "wrist", "buttock", "hip", "thigh", "knee", "shin", "leg", "foot",
                                                 "ankle", "toe", "clavicle"};
  for (const std::string& w : words(name)) {
    if (w == "left" || w == "l" || w.starts_with("left")) return 0;
    if (w == "right" || w == "r" || w.starts_with("right")) return 1;
    for (int side = 0; side < 2; ++side)
      if (w.size() > 1 && w[0] == kSides[side][0])
        for (const std::string& p : parts)
          if (w.compare(1, std::string::npos, p) == 0 || w.compare(1, p.size(), p) == 0) return side;
  }
  return std::nullopt;
}

bool isTwist(const std::string& name) {
  const std::string f = foldedJointName(name);
  return f.find("twist") != std::string::npos || f.find("roll") != std::string::npos;
}
bool isTip(const std::string& name) {
  const std::string f = foldedJointName(name);
  for (const char* tip : {"end", "nub", "top", "tip", "site"})
    if (f.ends_with(tip)) return true;
  return false;
}

struct Structure {
  const Skeleton& skeleton;
  std::vector<std::vector<std::size_t>> kids;  // children that are joints, not end sites
  std::vector<std::size_t> size, depth;        // joints in each subtree; longest chain in joints
  std::vector<glm::vec3> at;                   // where each joint is in the pose read

  explicit Structure(const Skeleton& s) : skeleton(s), kids(s.size()), size(s.size(), 1), depth(s.size(), 1) {
    for (std::size_t j = 0; j < s.size(); ++j)
      if (s.joints[j].parent >= 0 && !s.joints[j].endSite) kids[std::size_t(s.joints[j].parent)].push_back(j);
    for (std::size_t j = s.size(); j-- > 0;) {  // parents come before children
      for (std::size_t k : kids[j]) size[j] += size[k], depth[j] = std::max(depth[j], depth[k] + 1);
    }
  }
  float bone(std::size_t j) const { return glm::length(skeleton.joints[j].offset); }
  const std::string& name(std::size_t j) const { return skeleton.joints[j].name; }

  // From `start` down while there is one way on (twist joints skipped); a joint where the tree
  // branches ends it (a hand with fingers, a foot with toes and heel).
  std::vector<std::size_t> chain(std::size_t start) const {
    std::vector<std::size_t> out;
    for (std::size_t j = start;;) {
      if (!isTwist(name(j))) out.push_back(j);
      // On through the one child that is not a twist joint beside the bone (Unreal's
      // upperarm_twist_01_l hangs off the upper arm).
      std::vector<std::size_t> on;
      for (std::size_t k : kids[j])
        if (!isTwist(name(k))) on.push_back(k);
      if (on.size() != 1) break;
      j = on[0];
    }
    return out;
  }
  // The farthest point of a subtree along `direction` from `from`.
  float reach(std::size_t j, const glm::vec3& from, const glm::vec3& direction) const {
    float best = glm::dot(at[j] - from, direction);
    for (std::size_t k : kids[j]) best = std::max(best, reach(k, from, direction));
    return best;
  }
};

// The index in `chain` where two long bones in a row begin (upper arm and forearm, thigh and
// shin): the pair with the most length, its first joint at least `earliest`.
std::optional<std::size_t> longPair(const Structure& s, const std::vector<std::size_t>& chain) {
  std::optional<std::size_t> best;
  float longest = 0.0f;
  for (std::size_t i = 0; i + 2 < chain.size(); ++i) {
    const float length = s.bone(chain[i + 1]) + s.bone(chain[i + 2]);
    if (length > longest * 1.0001f) longest = length, best = i;
  }
  return best;
}

glm::vec3 snappedAxis(const glm::vec3& v) {
  const glm::vec3 a = glm::abs(v);
  if (a.x >= a.y && a.x >= a.z) return {v.x > 0 ? 1.0f : -1.0f, 0, 0};
  if (a.y >= a.z) return {0, v.y > 0 ? 1.0f : -1.0f, 0};
  return {0, 0, v.z > 0 ? 1.0f : -1.0f};
}

std::string axisName(const glm::vec3& axis) {
  const char* names = "xyz";
  for (int i = 0; i < 3; ++i)
    if (axis[i] != 0.0f) return std::string(axis[i] > 0 ? "+" : "-") + names[i];
  return "?";
}

glm::quat turnOnto(const glm::vec3& from, const glm::vec3& to) {
  if (glm::dot(from, to) < -0.999f) return glm::angleAxis(glm::pi<float>(), std::abs(from.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1));
  return glm::rotation(from, to);
}

// Which name map fits best: its names found in the skeleton, folded.
struct ConventionFit {
  const JointMap* map = nullptr;
  std::size_t found = 0;
};
ConventionFit bestConvention(const std::vector<JointMap>& maps, const std::map<std::string, std::size_t>& folded) {
  ConventionFit best;
  for (const JointMap& m : maps) {
    std::set<std::string> targets;
    std::size_t found = 0;
    for (const auto& [from, to] : m.joints)
      if (folded.count(foldedJointName(from)) && targets.insert(to).second) ++found;
    if (found > best.found) best = {&m, found};
  }
  return best;
}

void unitOf(SkeletonReading& r) {
  // A grown person's thigh and shin together: about 0.85 m.
  if (r.legLength <= 0.0f) return;
  const float perMetre = r.legLength / 0.85f;
  struct Unit {
    const char* name;
    float perMetre;
  };
  // CMU's captures are in the ASF's length unit, 0.45 inch (the file says so nowhere).
  constexpr Unit units[] = {{"m", 1.0f}, {"dm", 10.0f}, {"cmu (0.45 inch)", 17.72f}, {"inch", 39.37f}, {"cm", 100.0f}, {"mm", 1000.0f}};
  const Unit* best = nullptr;
  float closest = 1e9f;
  for (const Unit& u : units) {
    const float off = std::abs(std::log(perMetre / u.perMetre));
    if (off < closest) closest = off, best = &u;
  }
  if (best && closest < std::log(1.6f)) {
    r.unit = best->name;
    r.metresPerUnit = 1.0f / best->perMetre;
  }
}

}  // namespace

std::string foldedJointName(const std::string& name) {
  std::string out;
  std::string_view n = name;
  if (const std::size_t colon = n.rfind(':'); colon != std::string_view::npos) n.remove_prefix(colon + 1);  // "mixamorig:"
  for (char c : n)
    if (std::isalnum(static_cast<unsigned char>(c))) out += char(std::tolower(static_cast<unsigned char>(c)));
  for (const char* prefix : {"bip01", "bip001", "mixamorig", "def"})
    if (out.starts_with(prefix) && out.size() > std::string_view(prefix).size()) out.erase(0, std::string_view(prefix).size());
  return out;
}

void restFromFirstFrame(Skeleton& skeleton, Clip& clip) {
  if (clip.frameCount() == 0 || clip.jointCount != skeleton.size()) return;
  const std::size_t n = skeleton.size();
  // World rotations of a frame; the new world rotation is that of the first frame undone.
  auto worldOf = [&](std::size_t f, std::vector<glm::quat>& world) {
    const JointPose* pose = clip.poses.data() + f * n;
    for (std::size_t j = 0; j < n; ++j) {
      const int parent = skeleton.joints[j].parent;
      world[j] = (parent < 0 ? glm::quat(1, 0, 0, 0) : world[std::size_t(parent)]) * pose[j].rotation;
    }
  };
  std::vector<glm::quat> first(n), world(n), rebased(n);
  worldOf(0, first);
  for (std::size_t f = 0; f < clip.frameCount(); ++f) {
    worldOf(f, world);
    JointPose* pose = clip.poses.data() + f * n;
    for (std::size_t j = 0; j < n; ++j) {
      rebased[j] = world[j] * glm::inverse(first[j]);
      const int parent = skeleton.joints[j].parent;
      pose[j].rotation = glm::normalize(parent < 0 ? rebased[j] : glm::inverse(rebased[std::size_t(parent)]) * rebased[j]);
      if (parent >= 0) pose[j].translation = first[std::size_t(parent)] * pose[j].translation;
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    Joint& joint = skeleton.joints[j];
    if (joint.parent >= 0) joint.offset = first[std::size_t(joint.parent)] * joint.offset;
    joint.restRotation = glm::quat(1, 0, 0, 0);
  }
}

void turnUpright(Skeleton& skeleton, Clip& clip, const glm::quat& toYUp) {
  const glm::quat back = glm::inverse(toYUp);
  for (Joint& j : skeleton.joints) {
    j.offset = toYUp * j.offset;
    j.restRotation = glm::normalize(toYUp * j.restRotation * back);
  }
  for (std::size_t f = 0; f < clip.frameCount(); ++f) {
    JointPose* pose = clip.poses.data() + f * clip.jointCount;
    for (std::size_t j = 0; j < clip.jointCount; ++j) {
      pose[j].translation = toYUp * pose[j].translation;
      pose[j].rotation = glm::normalize(toYUp * pose[j].rotation * back);
    }
  }
}

Result<SkeletonReading> readSkeleton(const Skeleton& source, const Clip* clip, const std::vector<JointMap>& maps,
                                     const Skeleton& target, const MappingOverrides& overrides) {
  if (source.joints.empty()) return Error{"the skeleton has no joints"};
  SkeletonReading r;
  Structure s(source);

  // The pose to read directions from: the first frame, which is what plays (a rest pose may be
  // a zero pose with every bone along one axis); the rest pose without a clip.
  const std::vector<glm::vec3> rest = restWorldPositions(source);
  s.at = rest;
  {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : rest) lo = glm::min(lo, p), hi = glm::max(hi, p);
    glm::vec3 e = hi - lo;
    std::sort(&e[0], &e[0] + 3);
    if (e[1] < 0.2f * e[2] && clip && clip->frameCount() > 0) {
      r.restFromFirstFrame = true;
      r.notes.push_back("the rest pose lies along one line (a zero pose); the first frame is taken as the rest");
    }
  }
  const bool framed = clip && clip->frameCount() > 0 && clip->jointCount == source.size();
  if (framed) {
    std::vector<glm::mat4> model(source.size());
    localToModel(source, clip->frame(0), model);
    for (std::size_t j = 0; j < source.size(); ++j) s.at[j] = glm::vec3(model[j][3]);
  }

  // --- the limbs from the hierarchy ---
  std::size_t hub = 0;
  while (s.kids[hub].size() == 1) hub = s.kids[hub][0];
  std::map<std::string, std::size_t> labels;  // target name → source joint
  std::vector<std::size_t> legs, arms;
  std::vector<std::size_t> spine;  // pelvis's spine child onward, to the head
  if (!s.kids[hub].empty()) {
    std::vector<std::size_t> children = s.kids[hub];
    std::sort(children.begin(), children.end(), [&](std::size_t a, std::size_t b) { return s.size[a] > s.size[b]; });
    // The spine is the branch that branches again (into arms and head); failing that, the
    // largest of three or more. Two plain chains are legs with no body above them.
    auto branches = [&](auto& self, std::size_t j) -> bool {
      if (s.kids[j].size() >= 2) return true;
      return !s.kids[j].empty() && self(self, s.kids[j][0]);
    };
    std::optional<std::size_t> spineStart;
    for (std::size_t c : children)
      if (!spineStart && branches(branches, c)) spineStart = c;
    if (!spineStart && children.size() >= 3) spineStart = children[0];
    for (std::size_t c : children)
      if (c != spineStart && s.depth[c] >= 3) legs.push_back(c);
    // Both legs under one more joint ("pelvis" below "hips").
    if (legs.size() == 1 && s.kids[legs[0]].size() >= 2 && s.chain(legs[0]).size() <= 2) {
      const std::size_t under = s.chain(legs[0]).back();
      legs.clear();
      for (std::size_t k : s.kids[under])
        if (s.depth[k] >= 3) legs.push_back(k);
    }
    labels["pelvis"] = hub;
    // Up the spine: at each branch the way on is the child reaching farthest along the spine;
    // long side branches are arms.
    for (std::size_t j = spineStart.value_or(hub); spineStart;) {
      spine.push_back(j);
      if (s.kids[j].empty()) break;
      if (s.kids[j].size() == 1) {
        j = s.kids[j][0];
        continue;
      }
      const glm::vec3 along = s.at[j] - s.at[hub];
      const glm::vec3 direction = glm::length(along) > 1e-6f ? glm::normalize(along) : glm::vec3(0, 1, 0);
      std::vector<std::size_t> ways;
      for (std::size_t k : s.kids[j])
        if (s.depth[k] >= 2 || s.kids[j].size() <= 3) ways.push_back(k);
      const auto on = std::max_element(ways.begin(), ways.end(), [&](std::size_t a, std::size_t b) {
        return s.reach(a, s.at[j], direction) < s.reach(b, s.at[j], direction);
      });
      bool armsHere = false;
      for (std::size_t k : s.kids[j])
        if (k != *on && s.depth[k] >= 3) arms.push_back(k), armsHere = true;
      // A head with eyes and a jaw branches too, into short chains: it ends the spine.
      if (!armsHere && arms.size() >= 2) break;
      j = *on;
    }
  }
  // Two arms and two legs at most: the largest.
  auto keepTwo = [&](std::vector<std::size_t>& limbs) {
    std::sort(limbs.begin(), limbs.end(), [&](std::size_t a, std::size_t b) { return s.size[a] > s.size[b]; });
    if (limbs.size() > 2) limbs.resize(2);
  };
  keepTwo(arms);
  keepTwo(legs);

  // The head: the spine's last joint, but not a tip ("HeadTop_End", "head_end").
  while (spine.size() > 1 && s.kids[spine.back()].empty() && isTip(s.name(spine.back()))) spine.pop_back();
  std::optional<std::size_t> armRoot;  // index in `spine` the arms leave from
  for (std::size_t i = 0; i < spine.size(); ++i)
    for (std::size_t a : arms)
      if (source.joints[a].parent == int(spine[i])) armRoot = armRoot ? std::max(*armRoot, i) : i;
  if (!spine.empty() && (arms.size() == 2 || spine.size() >= 2)) {
    labels["head"] = spine.back();
    const std::size_t chest = armRoot ? *armRoot : (spine.size() >= 3 ? spine.size() - 3 : 0);
    if (chest + 1 < spine.size() - 1) labels["neck"] = spine[chest + 1];
    const std::size_t m = std::min(chest + 1, spine.size() - 1);  // spine joints below the neck
    if (m >= 1) labels["spine_03"] = spine[m - 1];
    if (m >= 2) labels["spine_01"] = spine[0];
    if (m >= 3) labels["spine_02"] = spine[m / 2];
  }

  // Up: from the feet to the head, in the pose read.
  std::vector<std::vector<std::size_t>> legChains, armChains;
  for (std::size_t l : legs) legChains.push_back(s.chain(l));
  for (std::size_t a : arms) armChains.push_back(s.chain(a));
  glm::vec3 up(0, 1, 0);
  if (labels.count("head") && !legChains.empty()) {
    glm::vec3 feet(0.0f);
    for (const auto& c : legChains) feet += s.at[c.back()];
    feet /= float(legChains.size());
    const glm::vec3 body = s.at[labels["head"]] - feet;
    if (glm::length(body) > 1e-6f) up = snappedAxis(body);
    if (framed) {
      glm::vec3 restFeet(0.0f);
      for (const auto& c : legChains) restFeet += rest[c.back()];
      const glm::vec3 restBody = rest[labels["head"]] - restFeet / float(legChains.size());
      if (glm::length(restBody) > 1e-6f && snappedAxis(restBody) != up)
        r.notes.push_back("the rest pose stands along " + axisName(snappedAxis(restBody)) + ", the first frame along " +
                          axisName(up) + "; the first frame, which is what plays, decides");
    }
  }
  if (overrides.up) {
    up = snappedAxis(*overrides.up);
    r.upGiven = true;
  }
  r.upAxis = axisName(up);
  r.toYUp = turnOnto(up, glm::vec3(0, 1, 0));

  // Sides: by name, else by where the limb lies (the capture faces +z, or -y when z is up).
  const glm::vec3 forward = std::abs(up.z) > 0.5f ? glm::vec3(0, -1, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 leftward = glm::normalize(glm::cross(up, forward));
  bool guessedSides = false;
  auto sides = [&](const std::vector<std::vector<std::size_t>>& chains) {
    std::vector<int> out(chains.size(), 0);
    for (std::size_t i = 0; i < chains.size(); ++i) {
      std::optional<int> named;
      for (std::size_t j : chains[i])
        if (!named) named = sideOfName(s.name(j));
      out[i] = named ? *named : -1;
    }
    if (chains.size() == 2 && out[0] >= 0 && out[1] >= 0 && out[0] != out[1]) return out;
    // By position: the chain lying more to the body's left is the left one.
    guessedSides = true;
    for (std::size_t i = 0; i < chains.size(); ++i) {
      const float across = glm::dot(s.at[chains[i].front()] - s.at[hub], leftward);
      out[i] = across >= 0 ? 0 : 1;
    }
    if (chains.size() == 2 && out[0] == out[1]) {
      const float a = glm::dot(s.at[chains[0].front()], leftward), b = glm::dot(s.at[chains[1].front()], leftward);
      out[0] = a >= b ? 0 : 1, out[1] = 1 - out[0];
    }
    return out;
  };
  const std::vector<int> armSides = sides(armChains), legSides = sides(legChains);
  if (guessedSides) r.notes.push_back("the limbs' sides are read from where they lie, the capture taken to face " + axisName(forward));
  for (std::size_t i = 0; i < armChains.size(); ++i) {
    const std::string side = kSides[armSides[i]];
    // From the hand back: the chain ends at the hand (where the fingers branch, or its last
    // joint that is not a tip); bone lengths do not tell a long clavicle (CMU's) from an arm.
    std::vector<std::size_t> c = armChains[i];
    while (c.size() > 3 && s.kids[c.back()].empty() && isTip(s.name(c.back()))) c.pop_back();
    if (c.size() >= 3) {
      const std::size_t hand = c.size() - 1;
      labels["hand_" + side] = c[hand];
      labels["forearm_" + side] = c[hand - 1];
      labels["upperarm_" + side] = c[hand - 2];
      if (hand >= 3) labels["clavicle_" + side] = c[hand - 3];
    }
  }
  for (std::size_t i = 0; i < legChains.size(); ++i) {
    const std::string side = kSides[legSides[i]];
    const auto& c = legChains[i];
    if (auto t = longPair(s, c)) {
      labels["thigh_" + side] = c[*t];
      labels["calf_" + side] = c[*t + 1];
      labels["foot_" + side] = c[*t + 2];
      if (*t + 3 < c.size() && !isTip(s.name(c[*t + 3]))) labels["toes_" + side] = c[*t + 3];
      r.legLength = std::max(r.legLength, s.bone(c[*t + 1]) + s.bone(c[*t + 2]));
    }
  }

  // --- names ---
  std::map<std::string, std::size_t> folded;
  for (std::size_t j = 0; j < source.size(); ++j)
    if (!source.joints[j].endSite) folded.emplace(foldedJointName(source.joints[j].name), j);
  const ConventionFit fit = bestConvention(maps, folded);
  if (fit.map) {
    r.convention = fit.map->name;
    r.conventionJoints = fit.found;
  }
  // The convention's map, by the source's own names, if it names every limb; else the limbs
  // read from the structure.
  const bool unchecked = target.joints.empty();  // no avatar to check the biped's names against
  JointMap named{fit.map ? fit.map->name : "unknown", {}};
  std::set<std::string> namedTargets;
  if (fit.map)
    for (const auto& [from, to] : fit.map->joints)
      if (auto j = folded.find(foldedJointName(from)); j != folded.end() && (unchecked || target.find(to)) && namedTargets.insert(to).second)
        named.joints.emplace_back(source.joints[j->second].name, to);
  const bool namesSuffice = std::all_of(essentialJoints().begin(), essentialJoints().end(),
                                        [&](const std::string& t) { return namedTargets.count(t) > 0; });
  if (namesSuffice) {
    r.map = std::move(named);
  } else {
    r.byStructure = true;
    r.map.name = r.convention + " (limbs from the hierarchy)";
    for (const auto& [to, from] : labels)
      if (unchecked || target.find(to)) r.map.joints.emplace_back(source.joints[from].name, to);
  }
  if (overrides.metresPerUnit) {
    r.metresPerUnit = *overrides.metresPerUnit;
    r.unit = "given";
  } else {
    unitOf(r);
  }

  std::set<std::string> mappedTargets, mappedSources;
  for (const auto& [from, to] : r.map.joints) mappedTargets.insert(to), mappedSources.insert(from);
  std::set<std::string> missing;
  for (const std::string& t : essentialJoints())
    if (!mappedTargets.count(t)) missing.insert(limbOf(t));
  r.missing.assign(missing.begin(), missing.end());
  for (const Joint& j : source.joints)
    if (!j.endSite && !mappedSources.count(j.name)) r.leftOver.push_back(j.name);
  if (!r.missing.empty()) {
    std::set<std::string> found;
    for (const std::string& t : essentialJoints())
      if (mappedTargets.count(t) && !missing.count(limbOf(t))) found.insert(limbOf(t));
    std::string mapped;
    for (const auto& [from, to] : r.map.joints) mapped += (mapped.empty() ? "" : ", ") + from + "→" + to;
    return Error{"the skeleton lacks limbs a body needs: " + join(r.missing, ", ") + " not found; found: " +
                 (found.empty() ? std::string("none") : join(std::vector<std::string>(found.begin(), found.end()), ", ")) +
                 " (convention: " + r.convention +
                 (fit.map ? ", " + std::to_string(fit.found) + " of its names" : std::string(", no joint map's names")) +
                 "; mapped: " + (mapped.empty() ? "nothing" : mapped) + "; joints left over: " +
                 (r.leftOver.empty() ? "none" : join(r.leftOver, ", ")) + ")"};
  }
  return r;
}

Result<CaptureRetarget> retargetCapture(const Skeleton& source, const Clip& clip, const Skeleton& target,
                                        const std::vector<JointMap>& maps, const MappingOverrides& overrides,
                                        RetargetOptions options) {
  AVATARA_TRY(reading, readSkeleton(source, &clip, maps, target, overrides));
  Skeleton upright = source;
  Clip turned = clip;
  if (reading.restFromFirstFrame) restFromFirstFrame(upright, turned);
  turnUpright(upright, turned, reading.toYUp);
  // The legs' scale from the bones themselves, whatever pose the rest is in.
  auto legOf = [](const Skeleton& skeleton, const JointMap& map, const char* calf, const char* foot) -> float {
    std::string c, f;
    for (const auto& [from, to] : map.joints) {
      if (to == calf) c = from;
      if (to == foot) f = from;
    }
    auto ci = skeleton.find(c), fi = skeleton.find(f);
    if (!ci || !fi) return 0.0f;
    return glm::length(skeleton.joints[*ci].offset) + glm::length(skeleton.joints[*fi].offset);
  };
  JointMap identity;
  for (const Joint& j : target.joints) identity.joints.emplace_back(j.name, j.name);
  const float sourceLeg = legOf(upright, reading.map, "calf_left", "foot_left");
  const float targetLeg = legOf(target, identity, "calf_left", "foot_left");
  if (sourceLeg > 0.0f && targetLeg > 0.0f && !options.scale) options.scale = targetLeg / sourceLeg;
  // Facing: the hips' line in the first frame, turned to face +z (the avatar's forward).
  if (options.faceForward && turned.frameCount() > 0 && !options.forward) {
    auto sourceOf = [&](const char* to) -> std::optional<std::size_t> {
      for (const auto& [from, t] : reading.map.joints)
        if (t == to) return upright.find(from);
      return std::nullopt;
    };
    const auto left = sourceOf("thigh_left"), right = sourceOf("thigh_right");
    if (left && right) {
      std::vector<glm::mat4> model(upright.size());
      localToModel(upright, turned.frame(0), model);
      glm::vec3 across = glm::vec3(model[*left][3]) - glm::vec3(model[*right][3]);
      across.y = 0.0f;
      if (glm::length(across) > 1e-6f) options.forward = glm::cross(glm::normalize(across), glm::vec3(0, 1, 0));
    }
  }
  AVATARA_TRY(retargeted, retarget(upright, turned, target, reading.map, options));
  return CaptureRetarget{std::move(reading), std::move(retargeted)};
}

}  // namespace avatara::body
