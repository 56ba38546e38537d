#include "plugins/gltf/vrm_extension.h"

#include <algorithm>
#include <map>

namespace avatara::gltf {

namespace {

using Object = tinygltf::Value::Object;
using Array = tinygltf::Value::Array;

tinygltf::Value value(const std::string& text) { return tinygltf::Value(text); }
tinygltf::Value value(const char* text) { return tinygltf::Value(std::string(text)); }
tinygltf::Value value(double number) { return tinygltf::Value(number); }
tinygltf::Value value(bool flag) { return tinygltf::Value(flag); }

// VRM's presets and the target names that show them, the first one the file has.
struct Preset {
  const char* name;
  std::vector<std::vector<std::string>> binds;  // each bind: the first of its names found
};

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = {
      {"aa", {{"viseme_aa"}}},
      {"ih", {{"viseme_I"}}},
      {"ou", {{"viseme_U"}}},
      {"ee", {{"viseme_E"}}},
      {"oh", {{"viseme_O"}}},
      {"blink", {{"eyeBlinkLeft"}, {"eyeBlinkRight"}}},
      {"blinkLeft", {{"eyeBlinkLeft"}}},
      {"blinkRight", {{"eyeBlinkRight"}}},
      {"happy", {{"avatara_expression_happy", "avatara_expression_happiness", "avatara_expression_joy"}}},
      {"angry", {{"avatara_expression_angry", "avatara_expression_anger"}}},
      {"sad", {{"avatara_expression_sad", "avatara_expression_sadness"}}},
      {"relaxed", {{"avatara_expression_relaxed", "avatara_expression_calm", "avatara_expression_relief"}}},
      {"surprised", {{"avatara_expression_surprised", "avatara_expression_surprise"}}},
  };
  return list;
}

}  // namespace

std::string vrmBoneName(const std::string& mixamo) {
  static const std::map<std::string, std::string> central = {
      {"Hips", "hips"}, {"Spine", "spine"}, {"Spine1", "chest"}, {"Spine2", "upperChest"}, {"Neck", "neck"},
      {"Head", "head"}, {"LeftEye", "leftEye"}, {"RightEye", "rightEye"}};
  if (auto it = central.find(mixamo); it != central.end()) return it->second;
  static const std::map<std::string, std::string> sided = {
      {"UpLeg", "UpperLeg"}, {"Leg", "LowerLeg"}, {"Foot", "Foot"}, {"ToeBase", "Toes"}, {"Shoulder", "Shoulder"},
      {"Arm", "UpperArm"}, {"ForeArm", "LowerArm"}, {"Hand", "Hand"},
      {"HandThumb1", "ThumbMetacarpal"}, {"HandThumb2", "ThumbProximal"}, {"HandThumb3", "ThumbDistal"},
      {"HandIndex1", "IndexProximal"}, {"HandIndex2", "IndexIntermediate"}, {"HandIndex3", "IndexDistal"},
      {"HandMiddle1", "MiddleProximal"}, {"HandMiddle2", "MiddleIntermediate"}, {"HandMiddle3", "MiddleDistal"},
      {"HandRing1", "RingProximal"}, {"HandRing2", "RingIntermediate"}, {"HandRing3", "RingDistal"},
      {"HandPinky1", "LittleProximal"}, {"HandPinky2", "LittleIntermediate"}, {"HandPinky3", "LittleDistal"}};
  for (const char* side : {"Left", "Right"}) {
    const std::string prefix(side);
    if (!mixamo.starts_with(prefix)) continue;
    if (auto it = sided.find(mixamo.substr(prefix.size())); it != sided.end())
      return (prefix == "Left" ? "left" : "right") + it->second;
  }
  return "";
}

tinygltf::Value vrmExtension(const VrmInputs& in) {
  const VrmMeta& meta = *in.meta;
  Object vrm;
  vrm["specVersion"] = value("1.0");

  Object m;
  m["name"] = value(meta.name.empty() ? in.avatarName : meta.name);
  if (!meta.version.empty()) m["version"] = value(meta.version);
  Array authors;
  for (const std::string& a : meta.authors) authors.push_back(value(a));
  m["authors"] = tinygltf::Value(std::move(authors));
  if (!meta.copyright.empty()) m["copyrightInformation"] = value(meta.copyright);
  m["licenseUrl"] = value(meta.licenseUrl);
  m["avatarPermission"] = value(meta.avatarPermission);
  m["commercialUsage"] = value(meta.commercialUsage);
  m["allowExcessivelyViolentUsage"] = value(false);
  m["allowExcessivelySexualUsage"] = value(false);
  m["allowPoliticalOrReligiousUsage"] = value(false);
  m["allowAntisocialOrHateUsage"] = value(false);
  m["creditNotation"] = value("required");
  m["allowRedistribution"] = value(meta.allowRedistribution);
  m["modification"] = value(meta.modification);
  vrm["meta"] = tinygltf::Value(std::move(m));

  Object bones;
  for (const auto& [name, node] : in.joints) {
    const std::string bone = vrmBoneName(name);
    if (bone.empty()) continue;
    Object b;
    b["node"] = tinygltf::Value(node);
    bones[bone] = tinygltf::Value(std::move(b));
  }
  // VRM's upperChest needs a chest below it.
  if (bones.count("upperChest") && !bones.count("chest")) bones.erase("upperChest");
  Object humanoid;
  humanoid["humanBones"] = tinygltf::Value(std::move(bones));
  vrm["humanoid"] = tinygltf::Value(std::move(humanoid));

  // Each expression binds its targets on every morphing mesh.
  const auto binds = [&](const std::vector<std::size_t>& targets) {
    Array list;
    for (int node : in.morphingNodes)
      for (std::size_t t : targets) {
        Object bind;
        bind["node"] = tinygltf::Value(node);
        bind["index"] = tinygltf::Value(int(t));
        bind["weight"] = value(1.0);
        list.push_back(tinygltf::Value(std::move(bind)));
      }
    return tinygltf::Value(std::move(list));
  };
  const auto indexOf = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(in.targetNames.begin(), in.targetNames.end(), name);
    if (it == in.targetNames.end()) return std::nullopt;
    return std::size_t(it - in.targetNames.begin());
  };
  const auto expression = [&](const std::vector<std::size_t>& targets, bool mouth, bool blink) {
    Object e;
    e["morphTargetBinds"] = binds(targets);
    e["isBinary"] = value(false);
    // A blink over a viseme or an expression is fine; an expression with its own eyelids
    // (surprised, happy) blocks the blink, as VRM's presets usually do.
    e["overrideBlink"] = value(blink ? "block" : "none");
    e["overrideLookAt"] = value("none");
    e["overrideMouth"] = value(mouth ? "block" : "none");
    return tinygltf::Value(std::move(e));
  };
  Object preset, custom;
  for (const Preset& p : presets()) {
    std::vector<std::size_t> targets;
    for (const auto& names : p.binds)
      for (const std::string& n : names)
        if (auto t = indexOf(n)) {
          targets.push_back(*t);
          break;
        }
    const std::string name = p.name;
    const bool emotion = name == "happy" || name == "angry" || name == "sad" || name == "relaxed" || name == "surprised";
    preset[name] = expression(targets, false, emotion);
  }
  preset["neutral"] = expression({}, false, false);
  const std::string prefix = "avatara_expression_";
  for (std::size_t t = 0; t < in.targetNames.size(); ++t) {
    const std::string& n = in.targetNames[t];
    if (!n.starts_with(prefix)) continue;
    std::string name = n.substr(prefix.size());
    if (preset.count(name)) name = n;  // a knowledge base's "happy" stays apart from the preset
    custom[name] = expression({t}, false, false);
  }
  Object expressions;
  expressions["preset"] = tinygltf::Value(std::move(preset));
  expressions["custom"] = tinygltf::Value(std::move(custom));
  vrm["expressions"] = tinygltf::Value(std::move(expressions));

  // The eyes turn on their joints, as far as the eyeLook targets turn them.
  const auto range = [](double degrees) {
    Object r;
    r["inputMaxValue"] = value(90.0);
    r["outputScale"] = value(degrees);
    return tinygltf::Value(std::move(r));
  };
  Object lookAt;
  lookAt["type"] = value("bone");
  lookAt["offsetFromHeadBone"] = tinygltf::Value(Array{value(double(in.lookAtOffset.x)), value(double(in.lookAtOffset.y)),
                                                       value(double(in.lookAtOffset.z))});
  lookAt["rangeMapHorizontalInner"] = range(30.0);
  lookAt["rangeMapHorizontalOuter"] = range(30.0);
  lookAt["rangeMapVerticalDown"] = range(30.0);
  lookAt["rangeMapVerticalUp"] = range(25.0);
  vrm["lookAt"] = tinygltf::Value(std::move(lookAt));
  return tinygltf::Value(std::move(vrm));
}

}  // namespace avatara::gltf
