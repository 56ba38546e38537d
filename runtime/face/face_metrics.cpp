#include "runtime/face/face_metrics.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::face {

namespace {

// The position of a landmark's vertex in a frame, if the landmark sits on the face mesh.
std::optional<glm::vec3> at(const model::Avatar& avatar, const model::AvatarFrame& frame, std::size_t faceMesh,
                            const std::string& name) {
  const model::Landmark* landmark = avatar.findLandmark(name);
  if (!landmark || !landmark->vertex) return std::nullopt;
  const model::MeshFrame& mesh = frame.meshes[faceMesh];
  if (mesh.instance->id != landmark->mesh) return std::nullopt;
  return mesh.positions[*landmark->vertex];
}

std::optional<float> gap(const model::Avatar& avatar, const model::AvatarFrame& frame, std::size_t faceMesh,
                         const std::string& upper, const std::string& lower) {
  auto u = at(avatar, frame, faceMesh, upper), l = at(avatar, frame, faceMesh, lower);
  if (!u || !l) return std::nullopt;
  return u->y - l->y;
}

}  // namespace

FaceMeasurements measure(const model::Avatar& avatar, const FaceModel& face, const model::AvatarFrame& rest,
                         const model::AvatarFrame& posed) {
  FaceMeasurements m;
  const std::size_t faceMesh = face.rig.faceMesh();
  const auto& before = rest.meshes[faceMesh].positions;
  const auto& after = posed.meshes[faceMesh].positions;
  const model::MeshInstance& mesh = *rest.meshes[faceMesh].instance;

  for (const NamedRegion& named : face.layout.regions) {
    const model::Region region = model::selectRegion(named.definition, mesh.mesh.positions, mesh.mesh.normals);
    RegionMotion motion{named.name};
    float weightSum = 0.0f;
    for (std::size_t i = 0; i < region.vertices.size(); ++i) {
      const float d = glm::length(after[region.vertices[i]] - before[region.vertices[i]]);
      motion.maxDisplacement = std::max(motion.maxDisplacement, d);
      motion.meanDisplacement += region.weights[i] * d;
      weightSum += region.weights[i];
    }
    if (weightSum > 0.0f) motion.meanDisplacement /= weightSum;
    m.regions.push_back(motion);
  }
  for (std::size_t i = 0; i < before.size(); ++i)
    m.maxDisplacement = std::max(m.maxDisplacement, glm::length(after[i] - before[i]));

  auto moved = [&](const std::string& name) -> std::optional<glm::vec3> {
    auto a = at(avatar, rest, faceMesh, name), b = at(avatar, posed, faceMesh, name);
    if (!a || !b) return std::nullopt;
    return *b - *a;
  };
  m.mouthCornerLeft = moved("mouth_corner_left");
  m.mouthCornerRight = moved("mouth_corner_right");
  m.restLipGap = gap(avatar, rest, faceMesh, "upper_lip_center", "lower_lip_center");
  m.lipGap = gap(avatar, posed, faceMesh, "upper_lip_center", "lower_lip_center");
  m.restEyelidGapLeft = gap(avatar, rest, faceMesh, "upper_lid_left", "lower_lid_left");
  m.eyelidGapLeft = gap(avatar, posed, faceMesh, "upper_lid_left", "lower_lid_left");
  m.restEyelidGapRight = gap(avatar, rest, faceMesh, "upper_lid_right", "lower_lid_right");
  m.eyelidGapRight = gap(avatar, posed, faceMesh, "upper_lid_right", "lower_lid_right");
  return m;
}

}  // namespace avatara::face
