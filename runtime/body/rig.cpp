#include "runtime/body/rig.h"

#include <algorithm>

#include "runtime/body/biped.h"
#include "runtime/body/finger_fit.h"
#include "runtime/body/rigid_regions.h"
#include "runtime/body/weight_smoothing.h"

namespace avatara::body {

std::vector<glm::mat4> inverseBindMatrices(const Skeleton& skeleton) {
  std::vector<glm::mat4> bind(skeleton.size());
  const std::vector<JointPose> rest = restPose(skeleton);
  localToModel(skeleton, rest, bind);
  for (glm::mat4& m : bind) m = glm::inverse(m);
  return bind;
}

Result<std::size_t> addFingerMarkers(const BipedTemplate& biped, const geometry::Mesh& mesh, Markers& markers) {
  AVATARA_TRY(skeleton, fitSkeleton(biped, markers));
  const std::size_t n = skeleton.size();
  std::size_t added = 0;
  for (std::size_t hand = 0; hand < n; ++hand) {
    if (!isHand(skeleton, hand)) continue;
    // The hand's fingers: every joint below it (parents come first, so one pass finds them).
    std::vector<char> below(n, 0);
    std::vector<std::size_t> fingers;
    for (std::size_t j = hand + 1; j < n; ++j) {
      const int p = skeleton.joints[j].parent;
      if (p >= 0 && (std::size_t(p) == hand || below[std::size_t(p)])) below[j] = 1, fingers.push_back(j);
    }
    const bool placed = std::all_of(fingers.begin(), fingers.end(), [&](std::size_t j) { return markers.count(skeleton.joints[j].name) > 0; });
    if (fingers.empty() || placed || fitFingersToMesh(skeleton, hand, mesh.positions) == 0) continue;
    std::vector<glm::mat4> world(n);
    localToModel(skeleton, restPose(skeleton), world);
    for (std::size_t j : fingers) {
      markers[skeleton.joints[j].name] = glm::vec3(world[j][3]);
      ++added;
    }
  }
  return added;
}

Result<Rig> buildRig(const BipedTemplate& biped, const std::string& meshId, const geometry::Mesh& mesh,
                     const Markers* markers) {
  Rig rig;
  rig.mesh = meshId;
  if (markers) {
    rig.markers = *markers;
  } else {
    AVATARA_TRY(fitted, fitMarkers(mesh));
    rig.markers = std::move(fitted);
  }
  AVATARA_CHECK(addFingerMarkers(biped, mesh, rig.markers));
  AVATARA_TRY(skeleton, fitSkeleton(biped, rig.markers));
  rig.skeleton = std::move(skeleton);
  rig.shoulders = ShoulderRhythm(rig.skeleton);
  rig.inverseBind = inverseBindMatrices(rig.skeleton);
  rig.envelopes = fitEnvelopes(rig.skeleton, mesh.positions, mesh.triangles);
  // Envelopes, then a short diffusion over the skin to soften the seams between them.
  rig.weights = diffuseWeights(envelopeWeights(rig.skeleton, rig.envelopes, mesh.positions, mesh.triangles), mesh.triangles, mesh.vertexCount(), 4.0f);
  return rig;
}

std::array<Eyeball, 2> eyeballs(std::span<const glm::vec3> positions) {
  glm::vec3 lo[2] = {glm::vec3(1e9f), glm::vec3(1e9f)}, hi[2] = {glm::vec3(-1e9f), glm::vec3(-1e9f)};
  for (const glm::vec3& p : positions) {
    const int side = p.x >= 0.0f;
    lo[side] = glm::min(lo[side], p), hi[side] = glm::max(hi[side], p);
  }
  std::array<Eyeball, 2> out;
  for (int side = 0; side < 2; ++side) {
    if (lo[side].x > hi[side].x) continue;  // no vertex on this side
    const glm::vec3 extent = hi[side] - lo[side];
    out[side] = {0.5f * (lo[side] + hi[side]), 0.5f * std::max({extent.x, extent.y, extent.z})};
  }
  return out;
}

void lockEyeSockets(Rig& rig, std::span<const glm::vec3> skin,
                    const std::function<std::span<const glm::vec3>(const std::string& mesh)>& meshPositions) {
  std::vector<RigidRegion> regions;
  for (const RigidAttachment& a : rig.attachments) {
    if (!a.eyes) continue;
    for (const Eyeball& eye : eyeballs(meshPositions(a.mesh)))
      if (eye.radius > 0.0f) regions.push_back({eye.centre, 2.2f * eye.radius, 3.5f * eye.radius, std::uint16_t(a.joint)});
  }
  if (!regions.empty()) rig.weights = lockRegions(rig.weights, skin, regions);
}

void weightShells(Rig& rig) {
  for (SkinnedShell& shell : rig.shells) {
    std::vector<VertexInfluences> influences(shell.source.size());
    for (std::size_t v = 0; v < shell.source.size(); ++v) {
      const auto of = rig.weights.of(shell.source[v]);
      for (std::size_t k = 0; k < of.size() && k < kMaxInfluences; ++k) influences[v][k] = of[k];
    }
    shell.weights = SkinWeights::fromInfluences(influences);
  }
}

}  // namespace avatara::body
