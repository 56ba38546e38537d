#include "plugins/gltf/morph_targets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include <glm/gtc/quaternion.hpp>
#include <glm/geometric.hpp>

#include "runtime/body/rig.h"
#include "runtime/face/face_blend.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::gltf {

namespace {

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;

// Which side of the face an ARKit shape moves.
enum class Side { Both, Left, Right };

struct ActionUnitTerm {
  int id;
  float intensity;
};
struct ChannelTerm {
  const char* channel;  // a rig channel, or a pair's stem completed by the side
  float value;          // a contraction, or degrees for a rotator
};

// An ARKit blend shape as Avatara makes it. A sided shape takes the side's channels of its
// action units and half of their central ones (the jaw, the orbicularis), so that Left + Right
// make the whole unit.
struct ArkitShape {
  const char* name;
  Side side = Side::Both;
  std::vector<ActionUnitTerm> actionUnits{};
  std::vector<ChannelTerm> channels{};
  std::optional<EyeTurn> eyeTurn{};
  const char* zeroBecause = nullptr;
};

// Eye turns of the eyeLook shapes: about as far as eyes turn before the head follows.
constexpr float kLookSideways = 30.0f * kDegree, kLookUp = 25.0f * kDegree, kLookDown = 30.0f * kDegree;

const std::vector<ArkitShape>& arkitShapes() {
  static const std::vector<ArkitShape> shapes = {
      {"eyeBlinkLeft", Side::Left, {{45, 1}}},
      {"eyeLookDownLeft", Side::Left, {}, {}, EyeTurn{1, 0, -kLookDown}},
      {"eyeLookInLeft", Side::Left, {}, {}, EyeTurn{1, -kLookSideways, 0}},
      {"eyeLookOutLeft", Side::Left, {}, {}, EyeTurn{1, kLookSideways, 0}},
      {"eyeLookUpLeft", Side::Left, {}, {}, EyeTurn{1, 0, kLookUp}},
      {"eyeSquintLeft", Side::Left, {{7, 1}}},
      {"eyeWideLeft", Side::Left, {{5, 1}}},
      {"eyeBlinkRight", Side::Right, {{45, 1}}},
      {"eyeLookDownRight", Side::Right, {}, {}, EyeTurn{0, 0, -kLookDown}},
      {"eyeLookInRight", Side::Right, {}, {}, EyeTurn{0, kLookSideways, 0}},
      {"eyeLookOutRight", Side::Right, {}, {}, EyeTurn{0, -kLookSideways, 0}},
      {"eyeLookUpRight", Side::Right, {}, {}, EyeTurn{0, 0, kLookUp}},
      {"eyeSquintRight", Side::Right, {{7, 1}}},
      {"eyeWideRight", Side::Right, {{5, 1}}},
      {"jawForward", Side::Both, {}, {}, {}, "the jaw rotator only opens and closes"},
      {"jawLeft", Side::Both, {}, {}, {}, "the jaw rotator only opens and closes"},
      {"jawRight", Side::Both, {}, {}, {}, "the jaw rotator only opens and closes"},
      {"jawOpen", Side::Both, {}, {{"jaw", 24}}},
      {"mouthClose", Side::Both, {}, {}, {}, "the lips follow the jaw; no muscle closes them over an open jaw"},
      {"mouthFunnel", Side::Both, {{22, 1}}},
      {"mouthPucker", Side::Both, {{18, 1}}},
      {"mouthLeft", Side::Both, {}, {}, {}, "no muscle of the layout pulls the whole mouth sideways"},
      {"mouthRight", Side::Both, {}, {}, {}, "no muscle of the layout pulls the whole mouth sideways"},
      {"mouthSmileLeft", Side::Left, {{12, 1}}},
      {"mouthSmileRight", Side::Right, {{12, 1}}},
      {"mouthFrownLeft", Side::Left, {{15, 1}}},
      {"mouthFrownRight", Side::Right, {{15, 1}}},
      {"mouthDimpleLeft", Side::Left, {{14, 1}}},
      {"mouthDimpleRight", Side::Right, {{14, 1}}},
      {"mouthStretchLeft", Side::Left, {{20, 1}}},
      {"mouthStretchRight", Side::Right, {{20, 1}}},
      {"mouthRollLower", Side::Both, {}, {{"lower_lip", -25}}},
      {"mouthRollUpper", Side::Both, {}, {{"upper_lip", -8}}},
      {"mouthShrugLower", Side::Both, {{17, 1}}},
      {"mouthShrugUpper", Side::Both, {{17, 0.5f}, {10, 0.3f}}},
      {"mouthPressLeft", Side::Left, {{24, 1}}},
      {"mouthPressRight", Side::Right, {{24, 1}}},
      {"mouthLowerDownLeft", Side::Left, {{16, 1}}},
      {"mouthLowerDownRight", Side::Right, {{16, 1}}},
      {"mouthUpperUpLeft", Side::Left, {{10, 1}}},
      {"mouthUpperUpRight", Side::Right, {{10, 1}}},
      {"browDownLeft", Side::Left, {{4, 1}}},
      {"browDownRight", Side::Right, {{4, 1}}},
      {"browInnerUp", Side::Both, {{1, 1}}},
      {"browOuterUpLeft", Side::Left, {{2, 1}}},
      {"browOuterUpRight", Side::Right, {{2, 1}}},
      {"cheekPuff", Side::Both, {}, {}, {}, "the muscle face has no cheek inflation"},
      {"cheekSquintLeft", Side::Left, {{6, 1}}},
      {"cheekSquintRight", Side::Right, {{6, 1}}},
      {"noseSneerLeft", Side::Left, {{9, 1}}},
      {"noseSneerRight", Side::Right, {{9, 1}}},
      {"tongueOut", Side::Both, {}, {}, {}, "the tongue is carried by the jaw and has no muscles"},
  };
  return shapes;
}

// Oculus's 15 visemes, in their order; `sil` is the neutral face.
constexpr const char* kOculusVisemes[] = {"sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "I", "O", "U"};

// Names older descriptions gave Oculus visemes (VRM's), read as Oculus's own.
std::string oculusName(const std::string& written) {
  if (written == "ih") return "I";
  if (written == "oh") return "O";
  if (written == "ou") return "U";
  return written;
}

// Adds an action unit's channels for one side: the side's own (as the muscle layout declares
// them), and half the central ones.
void addSidedActionUnit(face::FaceBlend& blend, const face::FaceModel& face, std::size_t au, float intensity, Side side) {
  const face::Side wanted = side == Side::Left ? face::Side::Left : face::Side::Right;
  for (const face::BoundKnowledge::Term& t : face.bound.actionUnitChannels(au)) {
    const face::Side channelSide = face.layout.sideOf(face.rig.channelName(t.index));
    const float share = channelSide == face::Side::Centre ? 0.5f : channelSide == wanted ? 1.0f : 0.0f;
    blend.addChannel(t.index, t.value * std::min(intensity, 1.0f) * share);
  }
}

std::string twoDigits(int n) { return (n < 10 ? "0" : "") + std::to_string(n); }

std::string describeActionUnits(const std::vector<ActionUnitTerm>& units) {
  std::string text;
  for (const ActionUnitTerm& u : units) {
    if (!text.empty()) text += " + ";
    text += "AU " + std::to_string(u.id);
    if (u.intensity != 1.0f) {
      char buffer[16];
      std::snprintf(buffer, sizeof buffer, " × %.2g", double(u.intensity));
      text += buffer;
    }
  }
  return text;
}

}  // namespace

const char* toString(TargetSet set) {
  switch (set) {
    case TargetSet::Oculus: return "oculus";
    case TargetSet::ARKit: return "arkit";
    case TargetSet::Viseme: return "viseme";
    case TargetSet::Expression: return "expression";
    case TargetSet::Channel: return "channel";
  }
  return "";
}

namespace {

// Each channel alone. A rotator's side (opening, closing) gets two in-betweens: half its limit
// and all of it, so a linear player follows the arc through two chords instead of one.
void addChannelRecipes(const face::FaceModel& face, std::vector<TargetRecipe>& recipes) {
  const face::FaceRig& rig = face.rig;
  for (std::size_t c = 0; c < rig.channelCount(); ++c) {
    const std::string& name = rig.channelName(c);
    const auto add = [&](std::string suffix, float value, std::string madeFrom) {
      face::FacePose pose = rig.neutral();
      pose.values[c] = value;
      recipes.push_back({.name = "avatara_channel_" + name + suffix, .set = TargetSet::Channel, .madeFrom = std::move(madeFrom),
                         .pose = std::move(pose), .channel = c});
    };
    const face::Rotator* rotator = rig.rotator(c);
    if (!rotator) {
      add("", 1.0f, "muscle " + name + " at full contraction");
      continue;
    }
    const auto degrees = [](float radians) { return std::to_string(int(std::lround(radians / kDegree))) + "°"; };
    for (const float limit : {rotator->maxAngle, rotator->minAngle}) {
      if (limit == 0.0f) continue;
      const std::string sign = limit > 0.0f ? "_pos" : "_neg";
      add(sign + "50", 0.5f * limit, name + " turned " + degrees(0.5f * limit) + " (half its limit)");
      add(sign + "100", limit, name + " turned " + degrees(limit) + " (its limit)");
    }
  }
}

}  // namespace

std::string oculusVisemeOf(const face::FaceModel& face, int viseme) {
  for (const face::Viseme& v : face.knowledge.visemes) {
    if (v.id != viseme) continue;
    const std::string name = oculusName(v.oculus);
    for (const char* known : kOculusVisemes)
      if (name == known) return name;
  }
  return "sil";
}

std::vector<TargetRecipe> targetRecipes(const face::FaceModel& face) {
  std::vector<TargetRecipe> recipes;
  face::FaceBlend blend(face.rig, face.bound);

  for (const char* oculus : kOculusVisemes) {
    TargetRecipe r{.name = std::string("viseme_") + oculus, .set = TargetSet::Oculus};
    const auto source = std::find_if(face.knowledge.visemes.begin(), face.knowledge.visemes.end(),
                                     [&](const face::Viseme& v) { return oculusName(v.oculus) == oculus; });
    if (std::string(oculus) == "sil") r.madeFrom = "zero: the neutral face";
    else if (source == face.knowledge.visemes.end()) r.madeFrom = "zero: no viseme of the knowledge base names it (oculus=\"" + std::string(oculus) + "\")";
    else {
      blend.clear();
      blend.addViseme(*face.bound.viseme(source->id));
      r.pose = blend.pose();
      r.viseme = source->id;
      r.madeFrom = "viseme " + std::to_string(source->id) + " (" + source->name + ")";
    }
    recipes.push_back(std::move(r));
  }

  for (const ArkitShape& shape : arkitShapes()) {
    TargetRecipe r{.name = shape.name, .set = TargetSet::ARKit};
    if (shape.zeroBecause) {
      r.madeFrom = std::string("zero: ") + shape.zeroBecause;
    } else if (shape.eyeTurn) {
      r.eyeTurn = shape.eyeTurn;
      const float degrees = std::round((shape.eyeTurn->yaw != 0 ? std::fabs(shape.eyeTurn->yaw) : std::fabs(shape.eyeTurn->pitch)) / kDegree);
      r.madeFrom = std::string(shape.eyeTurn->eye == 1 ? "left" : "right") + " eyeball turned " + std::to_string(int(degrees)) + "°";
    } else {
      blend.clear();
      std::string missing, channels;
      std::size_t found = 0;
      for (const ActionUnitTerm& u : shape.actionUnits) {
        const auto au = face.bound.actionUnit(u.id);
        if (!au) {
          missing += (missing.empty() ? "AU " : ", AU ") + std::to_string(u.id);
          continue;
        }
        ++found;
        if (shape.side == Side::Both) blend.addActionUnit(*au, u.intensity);
        else addSidedActionUnit(blend, face, *au, u.intensity, shape.side);
      }
      for (const ChannelTerm& c : shape.channels) {
        const auto channel = face.rig.channel(c.channel);
        if (!channel) {
          missing += (missing.empty() ? "" : ", ") + std::string(c.channel);
          continue;
        }
        ++found;
        const bool rotator = face::isRotator(face.rig.channelKind(*channel));
        blend.addChannel(*channel, rotator ? c.value * kDegree : c.value);
        channels += (channels.empty() ? "" : ", ") + std::string(c.channel) + " " + std::to_string(int(c.value)) + (rotator ? "°" : "");
      }
      if (found == 0) {
        r.madeFrom = "zero: the face defines none of " + missing;
      } else {
        r.pose = blend.pose();
        r.madeFrom = describeActionUnits(shape.actionUnits);
        if (!channels.empty()) r.madeFrom += (r.madeFrom.empty() ? "" : " + ") + channels;
        if (shape.side != Side::Both) r.madeFrom += shape.side == Side::Left ? ", left side" : ", right side";
        if (!missing.empty()) r.madeFrom += " (the face lacks " + missing + ")";
      }
    }
    recipes.push_back(std::move(r));
  }

  for (const face::Viseme& v : face.knowledge.visemes) {
    blend.clear();
    blend.addViseme(*face.bound.viseme(v.id));
    recipes.push_back({.name = "avatara_viseme_" + twoDigits(v.id), .set = TargetSet::Viseme,
                       .madeFrom = "viseme " + std::to_string(v.id) + " (" + v.name + ")", .pose = blend.pose(), .viseme = v.id});
  }
  for (std::size_t e = 0; e < face.knowledge.expressions.size(); ++e) {
    blend.clear();
    blend.addExpression(e);
    recipes.push_back({.name = "avatara_expression_" + face.knowledge.expressions[e].name, .set = TargetSet::Expression,
                       .madeFrom = "expression " + face.knowledge.expressions[e].name, .pose = blend.pose(), .expression = e});
  }
  addChannelRecipes(face, recipes);
  return recipes;
}

void evaluateRecipe(const model::Avatar& avatar, const face::FaceModel& face, const TargetRecipe& recipe,
                    model::AvatarFrame& frame) {
  model::resetToRest(avatar, frame);
  if (recipe.pose) face::evaluate(avatar, face.rig, *recipe.pose, frame);
  if (!recipe.eyeTurn || !avatar.rig()) return;
  for (const body::RigidAttachment& a : avatar.rig()->attachments) {
    if (!a.eyes) continue;
    const std::size_t mesh = *avatar.meshIndex(a.mesh);
    model::MeshFrame& eyes = frame.meshes[mesh];
    const auto halves = body::eyeballs(avatar.meshAt(mesh)->mesh.positions);
    const EyeTurn& turn = *recipe.eyeTurn;
    const glm::vec3 centre = halves[std::size_t(turn.eye)].centre;
    const glm::quat q = glm::angleAxis(turn.yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(-turn.pitch, glm::vec3(1, 0, 0));
    for (std::size_t v = 0; v < eyes.positions.size(); ++v) {
      const bool right = eyes.positions[v].x < 0.0f;
      if (right != (turn.eye == 0)) continue;
      eyes.positions[v] = centre + q * (eyes.positions[v] - centre);
      eyes.normals[v] = q * eyes.normals[v];
    }
  }
}

BakedTargets bakeTargets(const model::Avatar& avatar, const face::FaceModel& face, const Progress& progress) {
  BakedTargets baked;
  baked.recipes = targetRecipes(face);
  const model::AvatarFrame rest = model::restFrame(avatar);
  model::AvatarFrame frame = rest;
  baked.moved.resize(rest.meshes.size());
  for (std::size_t m = 0; m < rest.meshes.size(); ++m) baked.moved[m].assign(rest.meshes[m].positions.size(), false);
  const float tolerance2 = kMovedTolerance * kMovedTolerance;
  for (std::size_t t = 0; t < baked.recipes.size(); ++t) {
    auto& perMesh = baked.deltas.emplace_back(rest.meshes.size());
    if (!baked.recipes[t].zero()) {
      evaluateRecipe(avatar, face, baked.recipes[t], frame);
      for (std::size_t m = 0; m < rest.meshes.size(); ++m) {
        const auto& from = rest.meshes[m];
        const auto& to = frame.meshes[m];
        MeshDelta& delta = perMesh[m];
        for (std::uint32_t v = 0; v < from.positions.size(); ++v) {
          const glm::vec3 d = to.positions[v] - from.positions[v];
          if (glm::dot(d, d) <= tolerance2) continue;
          delta.vertices.push_back(v);
          delta.positions.push_back(d);
          delta.normals.push_back(to.normals[v] - from.normals[v]);
          baked.moved[m][v] = true;
        }
      }
    }
    if (progress) progress(t + 1, baked.recipes.size());
  }
  for (std::size_t m = 0; m < baked.moved.size(); ++m)
    if (std::find(baked.moved[m].begin(), baked.moved[m].end(), true) != baked.moved[m].end()) baked.morphingMeshes.push_back(m);
  return baked;
}

std::vector<float> channelWeights(const BakedTargets& baked, const face::FaceRig& rig, const face::FacePose& pose) {
  std::vector<float> weights(baked.recipes.size(), 0.0f);
  face::FacePose clamped = pose;
  rig.clamp(clamped);
  // The in-betweens of each channel and side, by their value: (value, target).
  std::vector<std::vector<std::pair<float, std::size_t>>> steps(rig.channelCount());
  for (std::size_t t = 0; t < baked.recipes.size(); ++t) {
    const TargetRecipe& r = baked.recipes[t];
    if (r.set == TargetSet::Channel && r.channel && *r.channel < steps.size()) steps[*r.channel].emplace_back(r.pose->values[*r.channel], t);
  }
  for (std::size_t c = 0; c < steps.size(); ++c) {
    const float v = clamped.values[c];
    if (v == 0.0f) continue;
    // This side's steps, nearest the rest first: 0 → first → second …
    std::vector<std::pair<float, std::size_t>> side;
    for (const auto& s : steps[c])
      if ((s.first > 0.0f) == (v > 0.0f)) side.push_back(s);
    std::sort(side.begin(), side.end(), [](const auto& a, const auto& b) { return std::fabs(a.first) < std::fabs(b.first); });
    // Between the step below v (the rest at first) and the one above it.
    float below = 0.0f;
    std::optional<std::size_t> belowTarget;
    bool placed = false;
    for (const auto& [value, target] : side) {
      if (std::fabs(v) <= std::fabs(value)) {
        const float share = (v - below) / (value - below);
        weights[target] += share;
        if (belowTarget) weights[*belowTarget] += 1.0f - share;
        placed = true;
        break;
      }
      below = value, belowTarget = target;
    }
    if (!placed && belowTarget) weights[*belowTarget] += 1.0f;  // past the last step (the clamp keeps v within it)
  }
  return weights;
}

void blendTargets(const model::Avatar& avatar, const BakedTargets& baked, const std::vector<float>& weights,
                  model::AvatarFrame& frame) {
  model::resetToRest(avatar, frame);
  for (std::size_t t = 0; t < weights.size() && t < baked.deltas.size(); ++t) {
    if (weights[t] == 0.0f) continue;
    for (std::size_t m = 0; m < baked.deltas[t].size(); ++m) {
      const MeshDelta& d = baked.deltas[t][m];
      auto& positions = frame.meshes[m].positions;
      for (std::size_t i = 0; i < d.vertices.size(); ++i) positions[d.vertices[i]] += weights[t] * d.positions[i];
    }
  }
}

double largestDistanceMillimetres(const model::Avatar& avatar, const model::AvatarFrame& a, const model::AvatarFrame& b) {
  double worst = 0.0;
  for (std::size_t m = 0; m < a.meshes.size(); ++m)
    for (std::size_t v = 0; v < a.meshes[m].positions.size(); ++v)
      worst = std::max(worst, double(glm::distance(a.meshes[m].positions[v], b.meshes[m].positions[v])));
  return worst * 1000.0 * double(avatar.metresPerUnit);
}

std::vector<BlendError> measureBlendError(const model::Avatar& avatar, const face::FaceModel& face, const BakedTargets& baked) {
  std::vector<BlendError> errors;
  model::AvatarFrame frame = model::restFrame(avatar), blended = frame;
  std::map<std::string, std::size_t> byName;
  for (std::size_t t = 0; t < baked.recipes.size(); ++t) byName[baked.recipes[t].name] = t;

  // The largest distance between the avatar's frame and the rest plus the weighted targets.
  const auto compare = [&](const std::vector<std::pair<std::size_t, float>>& sparse) {
    std::vector<float> weights(baked.recipes.size(), 0.0f);
    for (const auto& [t, w] : sparse) weights[t] = w;
    blendTargets(avatar, baked, weights, blended);
    return largestDistanceMillimetres(avatar, frame, blended);
  };

  face::FaceBlend blend(face.rig, face.bound);
  // Every viseme and expression at half intensity: the jaw's turn and the lips' roll are arcs,
  // their targets chords.
  for (std::size_t t = 0; t < baked.recipes.size(); ++t) {
    const TargetRecipe& r = baked.recipes[t];
    if (!r.pose || (r.set != TargetSet::Oculus && r.set != TargetSet::Expression && r.set != TargetSet::Viseme)) continue;
    blend.clear();
    if (r.expression) blend.addExpression(*r.expression);
    else blend.addViseme(*face.bound.viseme(r.viseme));
    face::FacePose pose;
    blend.pose(pose);
    for (float& value : pose.values) value *= 0.5f;  // half of the full pose, as a player's 0.5
    model::resetToRest(avatar, frame);
    face::evaluate(avatar, face.rig, pose, frame);
    errors.push_back({r.name + " at 0.5", compare({{t, 0.5f}})});
  }
  // Each Oculus viseme spoken with a full smile: action units saturate and channels clamp.
  const auto smileLeft = byName.find("mouthSmileLeft"), smileRight = byName.find("mouthSmileRight");
  const auto smileUnit = face.bound.actionUnit(12);
  if (smileLeft != byName.end() && smileRight != byName.end() && smileUnit) {
    for (std::size_t t = 0; t < baked.recipes.size(); ++t) {
      const TargetRecipe& r = baked.recipes[t];
      if (r.set != TargetSet::Oculus || !r.pose) continue;
      blend.clear();
      blend.addViseme(*face.bound.viseme(r.viseme));
      blend.addActionUnit(*smileUnit, 1.0f);
      model::resetToRest(avatar, frame);
      face::evaluate(avatar, face.rig, blend.pose(), frame);
      errors.push_back({r.name + " + mouthSmile", compare({{t, 1.0f}, {smileLeft->second, 1.0f}, {smileRight->second, 1.0f}})});
    }
  }
  return errors;
}

}  // namespace avatara::gltf
