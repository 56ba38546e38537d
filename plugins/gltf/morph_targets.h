// The muscle face baked into morph targets, for players that blend shapes linearly: each target
// is a face pose at full intensity minus the neutral face, on every mesh the face moves. The
// names are the ones engines look up — Oculus visemes (viseme_PP …), ARKit's 52 blend shapes
// (jawOpen, mouthSmileLeft …) — followed by Avatara's own: the paper's 20 visemes and every named
// expression. docs/export.md lists how each is made.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/face/face_rig.h"
#include "runtime/fwd.h"

namespace avatara::gltf {

// Channel: one channel of the muscle rig alone, what an animation is written in (a muscle at
// full contraction; a rotator at half and all of its limit on each side, as in-betweens).
enum class TargetSet { Oculus, ARKit, Viseme, Expression, Channel };
const char* toString(TargetSet set);

struct EyeTurn {
  int eye = 0;          // 0 the right eye (x < 0), 1 the left
  float yaw = 0.0f;     // radians, toward the avatar's left
  float pitch = 0.0f;   // radians, up
};

// How one morph target is made.
struct TargetRecipe {
  std::string name;
  TargetSet set = TargetSet::Oculus;
  std::string madeFrom{};             // for people: "viseme 1 (b p m)", "AU 12, left side", "zero: …"
  std::optional<face::FacePose> pose{};  // the face at full intensity, clamped as the runtime clamps
  std::optional<EyeTurn> eyeTurn{};      // an eyeball turned instead
  int viseme = 0;                      // the knowledge base's viseme it shows (1..20), or 0
  std::optional<std::size_t> expression{};  // the expression it shows, by index
  std::optional<std::size_t> channel{};     // the rig channel it is (TargetSet::Channel), at `pose`'s value
  bool zero() const { return !pose && !eyeTurn; }
};

// Every target, in the order the exported files list them: the 15 Oculus visemes, the 52 ARKit
// shapes, the knowledge base's visemes (avatara_viseme_01 …) and expressions
// (avatara_expression_<name>), then each rig channel alone (avatara_channel_<muscle>,
// avatara_channel_<rotator>_pos50/_pos100/_neg50/_neg100).
std::vector<TargetRecipe> targetRecipes(const face::FaceModel& face);

// The Oculus name of the knowledge base's viseme `viseme` ("PP", "aa"; older descriptions' VRM
// names read as Oculus's), or "sil" for the neutral mouth and a viseme that names none.
std::string oculusVisemeOf(const face::FaceModel& face, int viseme);

// One target on one mesh: the vertices it moves, with their position and normal deltas.
struct MeshDelta {
  std::vector<std::uint32_t> vertices;  // ascending
  std::vector<glm::vec3> positions, normals;
};

struct BakedTargets {
  std::vector<TargetRecipe> recipes;
  std::vector<std::vector<MeshDelta>> deltas;  // [target][frame mesh]
  std::vector<std::size_t> morphingMeshes;     // frame meshes some target moves, ascending
  std::vector<std::vector<bool>> moved;        // [frame mesh][vertex]: some target moves it
};

// A vertex moved less than this (metres) by every target is left to the body: what a viewer
// cannot see, and what keeps the head's targets off the neck and shoulders.
inline constexpr float kMovedTolerance = 2e-5f;

using Progress = std::function<void(std::size_t done, std::size_t total)>;

BakedTargets bakeTargets(const model::Avatar& avatar, const face::FaceModel& face, const Progress& progress = {});

// The avatar's own frame of a face pose, with the eyes turned if asked (rest space: no body pose).
void evaluateRecipe(const model::Avatar& avatar, const face::FaceModel& face, const TargetRecipe& recipe,
                    model::AvatarFrame& frame);

// The weights of every target that show `pose` through the channel targets alone (the named
// targets stay at 0): a muscle's contraction is its target's weight, since a muscle displaces
// linearly; a rotator's angle is split between the two in-betweens around it on its side, so
// its arc is followed through chords at half and all of its limit. Clamped as the rig clamps.
std::vector<float> channelWeights(const BakedTargets& baked, const face::FaceRig& rig, const face::FacePose& pose);

// The avatar's rest meshes plus the weighted targets: what a player that blends linearly shows.
void blendTargets(const model::Avatar& avatar, const BakedTargets& baked, const std::vector<float>& weights,
                  model::AvatarFrame& frame);

// The largest distance between the same vertex in two frames of the avatar, in millimetres.
double largestDistanceMillimetres(const model::Avatar& avatar, const model::AvatarFrame& a, const model::AvatarFrame& b);

// How far linear blending of the baked targets strays from the muscle face: for each visemes
// and expression at `weight` (the jaw turns and the clamps are not linear), and for each viseme
// spoken with a smile; the largest vertex error in millimetres.
struct BlendError {
  std::string what;     // "viseme_aa at 0.5", "viseme_aa + mouthSmile"
  double maxMillimetres = 0.0;
};
std::vector<BlendError> measureBlendError(const model::Avatar& avatar, const face::FaceModel& face, const BakedTargets& baked);

}  // namespace avatara::gltf
