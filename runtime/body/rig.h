// A rigged body: the biped fitted to the avatar's markers, its inverse bind matrices, Physique
// envelope weights for the skin mesh, and the meshes that ride rigidly on a joint (the eyes and
// the teeth on the head). Evaluating a body pose skins the skin mesh and moves those meshes.
#pragma once

#include <array>
#include <functional>
#include <span>

#include <string>
#include <vector>

#include "runtime/body/envelope_weights.h"
#include "runtime/body/marker_fit.h"
#include "runtime/body/shoulder_rhythm.h"
#include "runtime/body/skeleton.h"
#include "runtime/body/skin_weights.h"
#include "runtime/core/result.h"
#include "runtime/geometry/mesh.h"

namespace avatara::body {

struct RigidAttachment {
  std::string mesh;
  std::size_t joint = 0;
  bool eyes = false;  // eyeballs: each half of the mesh (left, right of the midplane) turns for gaze
};

// A mesh skinned with the skin's own weights, vertex by vertex: a garment made as a shell over
// the skin (geometry/shell.h), `source` giving each of its vertices the skin vertex it copies.
struct SkinnedShell {
  std::string mesh;
  std::vector<std::uint32_t> source;
  SkinWeights weights;  // copied from the rig's, for the shell's vertices
};

struct Rig {
  std::string mesh;                       // the skinned mesh's id
  Markers markers;
  Skeleton skeleton;                      // rest pose = the mesh's pose; rest rotations identity
  ShoulderRhythm shoulders;               // the girdle's share of a raised arm, for every pose
  std::vector<glm::mat4> inverseBind;     // L_j⁻¹
  std::vector<Envelope> envelopes;
  SkinWeights weights;
  std::vector<RigidAttachment> attachments;
  std::vector<SkinnedShell> shells;
};

// Gives every shell of the rig the skin weights of the vertices it was made from; call after
// buildRig and lockEyeSockets (a refit calls it again).
void weightShells(Rig& rig);

// The skeleton's bind matrices, inverted.
std::vector<glm::mat4> inverseBindMatrices(const Skeleton& skeleton);

struct BipedTemplate;

// For every hand (a joint four or more fingers leave) whose finger joints have no markers of
// their own: the template fitted to `markers`, its fingers moved onto the mesh's
// (body/finger_fit.h), and each finger joint's place added as a marker named after the joint,
// so `avatara rig` writes it with the others and an animator can move it. Returns how many
// markers it added.
Result<std::size_t> addFingerMarkers(const BipedTemplate& biped, const geometry::Mesh& mesh, Markers& markers);

// Fits the template to the markers (or, without markers, to markers estimated from the mesh's
// geometry; either way with addFingerMarkers), then computes envelopes, weights and inverse bind
// matrices for `mesh`.
Result<Rig> buildRig(const BipedTemplate& biped, const std::string& meshId, const geometry::Mesh& mesh,
                     const Markers* markers = nullptr);

// An eyeball of an `eyes` attachment: each half of the mesh, either side of the midplane, is
// one (as the evaluator turns them for gaze). [0] is the right eye (x < 0), [1] the left; a
// side without vertices has radius 0.
struct Eyeball {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
};
std::array<Eyeball, 2> eyeballs(std::span<const glm::vec3> positions);

// Once the rig's attachments are known: the skin around each eyeball of an `eyes` attachment
// (its lids and socket, out to 2.2 eyeball radii, blending back by 3.5) moves with the joint the
// eyes ride on, exactly (rigid_regions.h). `meshPositions` gives an attached mesh's rest
// positions by id. Call after buildRig and after adding attachments.
void lockEyeSockets(Rig& rig, std::span<const glm::vec3> skin,
                    const std::function<std::span<const glm::vec3>(const std::string& mesh)>& meshPositions);

}  // namespace avatara::body
