#include "runtime/face/face_metrics.h"

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

#include "runtime/core/angles.h"
#include "runtime/core/json_writer.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::face {

namespace {

// The frame of the mesh a landmark sits on, if it sits on a vertex of one.
const model::MeshFrame* meshOf(const model::AvatarFrame& frame, const model::Landmark& landmark) {
  if (!landmark.vertex) return nullptr;
  for (const model::MeshFrame& mesh : frame.meshes)
    if (mesh.instance->id == landmark.mesh) return &mesh;
  return nullptr;
}

// The position of a landmark's vertex in a frame, if the landmark sits on the face mesh.
std::optional<glm::vec3> at(const model::Avatar& avatar, const model::AvatarFrame& frame, std::size_t faceMesh,
                            const std::string& name) {
  const model::Landmark* landmark = avatar.findLandmark(name);
  if (!landmark || !landmark->vertex) return std::nullopt;
  const model::MeshFrame& mesh = frame.meshes[faceMesh];
  if (mesh.instance->id != landmark->mesh) return std::nullopt;
  return mesh.positions[*landmark->vertex];
}

// The lower lip: the face's vertices within this distance of the lower lip's centre at rest,
// not above it (the upper lip is as near) and not deep behind it (the mouth's lining).
constexpr float kLowerLipRadius = 0.007f, kLowerLipAbove = 0.0003f, kLowerLipDepth = 0.006f;
// The incisors: the teeth within this distance of the upper_incisor_edge landmark.
constexpr float kIncisorRadius = 0.005f;

std::optional<float> incisorToLowerLip(const model::Avatar& avatar, const model::AvatarFrame& rest,
                                       const model::AvatarFrame& posed, std::size_t faceMesh) {
  const model::Landmark* edge = avatar.findLandmark("upper_incisor_edge");
  const model::Landmark* lip = avatar.findLandmark("lower_lip_center");
  if (!edge || !lip || !lip->vertex) return std::nullopt;
  const model::MeshFrame* teethRest = meshOf(rest, *edge);
  const model::MeshFrame* teeth = meshOf(posed, *edge);
  if (!teeth || !teethRest || lip->mesh != posed.meshes[faceMesh].instance->id) return std::nullopt;
  // The incisors' crowns: the teeth's vertices near the landmark on the edge.
  const glm::vec3 tip = teethRest->positions[*edge->vertex];
  std::vector<glm::vec3> crown;
  for (std::size_t i = 0; i < teeth->positions.size(); ++i)
    if (glm::length(teethRest->positions[i] - tip) < kIncisorRadius) crown.push_back(teeth->positions[i]);
  const auto& before = rest.meshes[faceMesh].positions;
  const auto& after = posed.meshes[faceMesh].positions;
  const glm::vec3 centre = before[*lip->vertex];
  float nearest = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (glm::length(before[i] - centre) >= kLowerLipRadius || before[i].y > centre.y + kLowerLipAbove ||
        before[i].z < centre.z - kLowerLipDepth)
      continue;
    for (const glm::vec3& c : crown) nearest = std::min(nearest, glm::length(after[i] - c));
  }
  return nearest;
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
  auto width = [&](const model::AvatarFrame& frame) -> std::optional<float> {
    auto l = at(avatar, frame, faceMesh, "mouth_corner_left"), r = at(avatar, frame, faceMesh, "mouth_corner_right");
    if (!l || !r) return std::nullopt;
    return glm::length(*l - *r);
  };
  m.restLipWidth = width(rest);
  m.lipWidth = width(posed);
  if (auto upper = moved("upper_lip_center"), lower = moved("lower_lip_center"); upper && lower)
    m.lipProtrusion = 0.5f * (upper->z + lower->z);
  m.incisorToLowerLip = incisorToLowerLip(avatar, rest, posed, faceMesh);
  m.restEyelidGapLeft = gap(avatar, rest, faceMesh, "upper_lid_left", "lower_lid_left");
  m.eyelidGapLeft = gap(avatar, posed, faceMesh, "upper_lid_left", "lower_lid_left");
  m.restEyelidGapRight = gap(avatar, rest, faceMesh, "upper_lid_right", "lower_lid_right");
  m.eyelidGapRight = gap(avatar, posed, faceMesh, "upper_lid_right", "lower_lid_right");
  return m;
}

namespace {

void optionalVec3(JsonWriter& json, const char* name, const std::optional<glm::vec3>& v) {
  json.key(name);
  if (v) json.beginArray().value(v->x).value(v->y).value(v->z).endArray();
  else json.null();
}

void optionalNumber(JsonWriter& json, const char* name, const std::optional<float>& v) {
  json.key(name);
  if (v) json.value(*v);
  else json.null();
}

}  // namespace

std::string toJson(const FaceMeasurements& m, const FaceRig& rig, const FacePose& pose) {
  JsonWriter json;
  json.beginObject().key("units").value("metre").key("regions").beginArray();
  for (const auto& r : m.regions)
    json.beginObject().key("region").value(r.region).key("maxDisplacement").value(r.maxDisplacement)
        .key("meanDisplacement").value(r.meanDisplacement).endObject();
  json.endArray().key("maxDisplacement").value(m.maxDisplacement);
  optionalVec3(json, "mouthCornerLeft", m.mouthCornerLeft);
  optionalVec3(json, "mouthCornerRight", m.mouthCornerRight);
  optionalNumber(json, "lipGap", m.lipGap);
  optionalNumber(json, "restLipGap", m.restLipGap);
  optionalNumber(json, "lipWidth", m.lipWidth);
  optionalNumber(json, "restLipWidth", m.restLipWidth);
  optionalNumber(json, "lipProtrusion", m.lipProtrusion);
  optionalNumber(json, "incisorToLowerLip", m.incisorToLowerLip);
  optionalNumber(json, "eyelidGapLeft", m.eyelidGapLeft);
  optionalNumber(json, "eyelidGapRight", m.eyelidGapRight);
  optionalNumber(json, "restEyelidGapLeft", m.restEyelidGapLeft);
  optionalNumber(json, "restEyelidGapRight", m.restEyelidGapRight);
  json.key("channels").beginObject();
  for (std::size_t i = 0; i < rig.channelCount() && i < pose.values.size(); ++i)
    if (pose.values[i] != 0.0f) json.key(rig.channelName(i)).value(rig.rotator(i) ? degrees(double(pose.values[i])) : double(pose.values[i]));
  json.endObject().endObject();
  return json.text();
}

}  // namespace avatara::face
