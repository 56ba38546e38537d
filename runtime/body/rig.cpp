#include "runtime/body/rig.h"

#include "runtime/body/biped.h"
#include "runtime/body/weight_smoothing.h"

namespace avatara::body {

std::vector<glm::mat4> inverseBindMatrices(const Skeleton& skeleton) {
  std::vector<glm::mat4> bind(skeleton.size());
  const std::vector<JointPose> rest = restPose(skeleton);
  localToModel(skeleton, rest, bind);
  for (glm::mat4& m : bind) m = glm::inverse(m);
  return bind;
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
  AVATARA_TRY(skeleton, fitSkeleton(biped, rig.markers));
  rig.skeleton = std::move(skeleton);
  rig.inverseBind = inverseBindMatrices(rig.skeleton);
  rig.envelopes = fitEnvelopes(rig.skeleton, mesh.positions);
  // Envelopes, then a short diffusion over the skin to soften the seams between them.
  rig.weights = diffuseWeights(envelopeWeights(rig.envelopes, mesh.positions), mesh.triangles, mesh.vertexCount(), 4.0f);
  return rig;
}

}  // namespace avatara::body
