#include "runtime/player/performance_metrics.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <Eigen/Dense>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "runtime/body/carried_triangle.h"
#include "runtime/body/rig.h"
#include "runtime/core/json_writer.h"
#include "runtime/geometry/cone_volume.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/player/performance_player.h"

namespace avatara::player {

namespace {

// Where a rigid motion took a set of points' rest centre: the best rotation and translation
// from the rest points to the posed ones (Kabsch), applied to `centre`. Gaze turns an eyeball
// about its own centre, so that centre goes exactly where the head carries it when all is well.
glm::vec3 carriedCentre(const std::vector<std::size_t>& vertices, const std::vector<glm::vec3>& rest,
                        const std::vector<glm::vec3>& posed, const glm::vec3& centre) {
  Eigen::Vector3d meanRest = Eigen::Vector3d::Zero(), meanPosed = Eigen::Vector3d::Zero();
  for (std::size_t v : vertices) {
    meanRest += Eigen::Vector3d(rest[v].x, rest[v].y, rest[v].z);
    meanPosed += Eigen::Vector3d(posed[v].x, posed[v].y, posed[v].z);
  }
  meanRest /= double(vertices.size());
  meanPosed /= double(vertices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t v : vertices)
    covariance += (Eigen::Vector3d(posed[v].x, posed[v].y, posed[v].z) - meanPosed) *
                  (Eigen::Vector3d(rest[v].x, rest[v].y, rest[v].z) - meanRest).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d rotation = svd.matrixU() * d * svd.matrixV().transpose();
  const Eigen::Vector3d c = rotation * (Eigen::Vector3d(centre.x, centre.y, centre.z) - meanRest) + meanPosed;
  return {float(c.x()), float(c.y()), float(c.z())};
}

constexpr float kShoulderReach = 0.10f;  // metres round the shoulder joint: deltoid, armpit, the top of the chest

// A measure the frame may lack: its value, or null.
template <typename T>
void optionalNumber(JsonWriter& json, const char* name, const std::optional<T>& v) {
  json.key(name);
  if (!v) json.null();
  else if constexpr (std::is_floating_point_v<T>) json.value(*v);
  else json.value(*v);
}

}  // namespace

PerformanceMetrics::PerformanceMetrics(const model::Avatar& avatar) : avatar_(avatar) {
  upperLip_ = find("upper_lip_center"), lowerLip_ = find("lower_lip_center");
  cornerLeft_ = find("mouth_corner_left"), cornerRight_ = find("mouth_corner_right");
  upperLidLeft_ = find("upper_lid_left"), lowerLidLeft_ = find("lower_lid_left");
  upperLidRight_ = find("upper_lid_right"), lowerLidRight_ = find("lower_lid_right");
  const body::Rig* rig = avatar.rig();
  if (!rig) return;
  if (auto head = rig->skeleton.find("head")) head_ = int(*head);
  for (std::size_t j = 0; j < rig->skeleton.size() && root_ < 0; ++j)
    if (rig->skeleton.joints[j].parent < 0) root_ = int(j);
  if (head_ >= 0 && root_ >= 0 && rig->inverseBind.size() == rig->skeleton.size())
    restHeadAboveHips_ = glm::inverse(rig->inverseBind[std::size_t(head_)])[3].y - glm::inverse(rig->inverseBind[std::size_t(root_)])[3].y;
  // The shoulders: the skin round each upper arm joint at rest, in two halves — above the bone
  // (the deltoid's cap) and below it (the armpit) — and the volume each encloses.
  skin_ = avatar.meshIndex(rig->mesh);
  const char* sides[2] = {"right", "left"};
  for (int side = 0; side < 2; ++side) {
    auto upper = rig->skeleton.find(std::string("upperarm_") + sides[side]), fore = rig->skeleton.find(std::string("forearm_") + sides[side]);
    if (upper && fore) upperArm_[side] = int(*upper), forearm_[side] = int(*fore);
  }
  if (skin_) {
    const auto& positions = avatar.meshAt(*skin_)->mesh.positions;
    const auto& triangles = avatar.meshAt(*skin_)->mesh.triangles;
    auto restJoint = [&](int j) { return glm::vec3(glm::inverse(rig->inverseBind[std::size_t(j)])[3]); };
    for (int side = 0; side < 2; ++side) {
      if (upperArm_[side] < 0) continue;
      const glm::vec3 joint = restJoint(upperArm_[side]), along = glm::normalize(restJoint(forearm_[side]) - joint);
      const glm::vec3 above = glm::normalize(glm::vec3(0, 1, 0) - along.y * along);
      // The arm's side of the joint only (the torso beside it keeps its volume whatever the arm
      // does, and would hide the shoulder's loss): outward of the joint, away from the midline.
      const float outward = joint.x < 0.0f ? -1.0f : 1.0f;
      for (std::uint32_t t = 0; t < triangles.size(); ++t) {
        const auto& tri = triangles[t];
        if (!std::all_of(tri.begin(), tri.end(), [&](std::uint32_t v) {
              return glm::distance(positions[v], joint) < kShoulderReach && outward * (positions[v].x - joint.x) > -0.01f;
            }))
          continue;
        const glm::vec3 centroid = (positions[tri[0]] + positions[tri[1]] + positions[tri[2]]) / 3.0f;
        shoulderPatch_[side][glm::dot(centroid - joint, above) > 0.0f ? 0 : 1].push_back(t);
      }
      for (int half = 0; half < 2; ++half)
        restShoulderVolume_[side][half] = geometry::coneVolume(positions, triangles, shoulderPatch_[side][half], joint);
    }
  }
  if (skin_) {
    // Which bones carry each triangle (the test the crease corrective makes, body/carried_triangle.h).
    const geometry::Mesh& mesh = avatar.meshAt(*skin_)->mesh;
    for (const geometry::Triangle& t : mesh.triangles)
      if (auto carried = body::carryTriangle(rig->weights, mesh.positions, t)) carried_.push_back(*carried);
  }
  for (const body::RigidAttachment& a : rig->attachments) {
    if (!a.eyes) continue;
    eyesMesh_ = avatar.meshIndex(a.mesh);
    if (!eyesMesh_) break;
    const auto& positions = avatar.meshAt(*eyesMesh_)->mesh.positions;
    const auto balls = body::eyeballs(positions);
    for (std::size_t v = 0; v < positions.size(); ++v) eyeVertices_[positions[v].x >= 0.0f].push_back(v);
    for (int side = 0; side < 2; ++side) eyeCentre_[side] = balls[side].centre;
    // The skin in front of either eye, out to twice its radius: the lids and what frames them.
    if (skin_) {
      const geometry::Mesh& skin = avatar.meshAt(*skin_)->mesh;
      for (std::uint32_t t = 0; t < skin.triangles.size(); ++t)
        for (int side = 0; side < 2; ++side) {
          const glm::vec3 c = (skin.positions[skin.triangles[t][0]] + skin.positions[skin.triangles[t][1]] + skin.positions[skin.triangles[t][2]]) / 3.0f;
          if (balls[side].radius > 0.0f && glm::distance(c, balls[side].centre) < 2.0f * balls[side].radius && c.z > balls[side].centre.z) {
            lidPatch_.push_back(t);
            break;
          }
        }
    }
    break;
  }
}

std::array<std::optional<float>, 2> PerformanceMetrics::shoulderVolumes(const model::AvatarFrame& frame,
                                                                         std::span<const glm::mat4> joints) const {
  std::array<std::optional<float>, 2> out;
  if (!skin_) return out;
  const auto& positions = frame.meshes[*skin_].positions;
  const auto& triangles = avatar_.meshAt(*skin_)->mesh.triangles;
  for (int side = 0; side < 2; ++side) {
    if (upperArm_[side] < 0 || std::size_t(upperArm_[side]) >= joints.size()) continue;
    const glm::vec3 joint(joints[std::size_t(upperArm_[side])][3]);
    for (int half = 0; half < 2; ++half) {
      if (restShoulderVolume_[side][half] <= 0.0) continue;
      const float ratio = float(geometry::coneVolume(positions, triangles, shoulderPatch_[side][half], joint) / restShoulderVolume_[side][half]);
      out[side] = out[side] ? std::min(*out[side], ratio) : ratio;
    }
  }
  return out;
}

std::size_t PerformanceMetrics::exposedEyeball(const model::AvatarFrame& frame, const glm::mat4& headMotion) const {
  // In the head's rest frame, where forward is +z: an eyeball vertex is covered when some lid
  // triangle lies over it — its (x, y) inside the triangle's, the triangle in front.
  const glm::mat4 toRest = glm::inverse(headMotion);
  const auto& skinPositions = frame.meshes[*skin_].positions;
  const auto& triangles = avatar_.meshAt(*skin_)->mesh.triangles;
  std::vector<std::array<glm::vec3, 3>> lids;
  lids.reserve(lidPatch_.size());
  for (std::uint32_t t : lidPatch_) {
    std::array<glm::vec3, 3> corners;
    for (int i = 0; i < 3; ++i) corners[std::size_t(i)] = glm::vec3(toRest * glm::vec4(skinPositions[triangles[t][std::size_t(i)]], 1.0f));
    lids.push_back(corners);
  }
  std::size_t exposed = 0;
  const auto& eyes = frame.meshes[*eyesMesh_].positions;
  for (const auto& side : eyeVertices_)
    for (std::size_t v : side) {
      const glm::vec3 p(toRest * glm::vec4(eyes[v], 1.0f));
      bool covered = false;
      for (const auto& [a, b, c] : lids) {
        const float d = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (std::abs(d) < 1e-12f) continue;
        const float u = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / d;
        const float w = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / d;
        if (u < 0.0f || w < 0.0f || u + w > 1.0f) continue;
        if (a.z + u * (b.z - a.z) + w * (c.z - a.z) > p.z) {
          covered = true;
          break;
        }
      }
      if (!covered) ++exposed;
    }
  return exposed;
}

std::optional<std::size_t> PerformanceMetrics::invertedTriangles(const model::AvatarFrame& frame,
                                                                  std::span<const glm::mat4> joints) const {
  const body::Rig* rig = avatar_.rig();
  if (!skin_ || !rig || joints.size() != rig->inverseBind.size()) return std::nullopt;
  const auto& positions = frame.meshes[*skin_].positions;
  std::vector<glm::mat4> skinning(joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) skinning[j] = joints[j] * rig->inverseBind[j];
  std::size_t inverted = 0;
  for (const body::CarriedTriangle& c : carried_) inverted += body::insideOut(c, skinning, positions);
  return inverted;
}

std::optional<PerformanceMetrics::Landmark> PerformanceMetrics::find(const std::string& name) const {
  const model::Landmark* landmark = avatar_.findLandmark(name);
  if (!landmark || !landmark->vertex) return std::nullopt;
  const auto mesh = avatar_.meshIndex(landmark->mesh);
  if (!mesh) return std::nullopt;
  return Landmark{*mesh, *landmark->vertex};
}

void PerformanceMetrics::record(double t, const PerformancePlayer& player, const model::AvatarFrame& frame) {
  record(t, frame, player.joints(), player.gaze(), player.blinks());
}

void PerformanceMetrics::record(double t, const model::AvatarFrame& frame, std::span<const glm::mat4> joints, Gaze gaze,
                                std::span<const Blink> blinks) {
  FrameMetrics m;
  m.time = t;
  // The head's frame: its joint's motion from rest (identity without a rig or a head).
  glm::mat4 carried(1.0f);
  const body::Rig* rig = avatar_.rig();
  if (rig && head_ >= 0 && std::size_t(head_) < joints.size())
    carried = joints[std::size_t(head_)] * rig->inverseBind[std::size_t(head_)];
  const glm::vec3 up = glm::normalize(glm::vec3(carried[1]));
  auto position = [&](const std::optional<Landmark>& l) { return frame.meshes[l->mesh].positions[l->vertex]; };
  auto vertical = [&](const std::optional<Landmark>& a, const std::optional<Landmark>& b) -> std::optional<float> {
    if (!a || !b) return std::nullopt;
    return glm::dot(position(a) - position(b), up);
  };
  m.lipGap = vertical(upperLip_, lowerLip_);
  m.eyelidGapLeft = vertical(upperLidLeft_, lowerLidLeft_);
  m.eyelidGapRight = vertical(upperLidRight_, lowerLidRight_);
  if (cornerLeft_ && cornerRight_) m.lipWidth = glm::distance(position(cornerLeft_), position(cornerRight_));
  if (eyesMesh_) {
    const auto& rest = avatar_.meshAt(*eyesMesh_)->mesh.positions;
    const auto& posed = frame.meshes[*eyesMesh_].positions;
    for (int side = 0; side < 2; ++side) {
      if (eyeVertices_[side].size() < 3) continue;
      const glm::vec3 expected(carried * glm::vec4(eyeCentre_[side], 1.0f));
      m.eyeballOffset[side] = glm::distance(carriedCentre(eyeVertices_[side], rest, posed, eyeCentre_[side]), expected);
    }
  }
  if (rig && head_ >= 0 && std::size_t(head_) < joints.size()) m.headHeight = joints[std::size_t(head_)][3].y;
  if (rig && root_ >= 0 && std::size_t(root_) < joints.size()) m.hipsHeight = joints[std::size_t(root_)][3].y;
  m.shoulderVolume = shoulderVolumes(frame, joints);
  m.invertedTriangles = invertedTriangles(frame, joints);
  for (const Blink& b : blinks)
    if (t >= b.start && t <= b.end()) m.blink = std::max(m.blink, b.weightAt(t));
  if (m.blink >= 1.0f && eyesMesh_ && skin_ && !lidPatch_.empty()) m.exposedEyeball = exposedEyeball(frame, carried);
  m.gazeYaw = gaze.yaw, m.gazePitch = gaze.pitch;
  frames_.push_back(m);
}

std::string PerformanceMetrics::json(double fps, std::span<const Blink> planned) const {
  JsonWriter json;
  json.beginObject().key("units").value("metre, radian, second").key("fps").value(fps).key("frames").beginArray();
  float lipMax = 0.0f, eyeMax = 0.0f;
  std::optional<float> shoulderMin;
  std::optional<std::size_t> invertedMax, exposedMax;
  std::optional<float> uprightMin;  // the head's height over the hips, as a share of it at rest
  for (const FrameMetrics& m : frames_) {
    json.beginObject().key("time").value(m.time);
    optionalNumber(json, "lipGap", m.lipGap);
    optionalNumber(json, "lipWidth", m.lipWidth);
    optionalNumber(json, "eyelidGapLeft", m.eyelidGapLeft);
    optionalNumber(json, "eyelidGapRight", m.eyelidGapRight);
    optionalNumber(json, "eyeballOffsetRight", m.eyeballOffset[0]);
    optionalNumber(json, "eyeballOffsetLeft", m.eyeballOffset[1]);
    optionalNumber(json, "shoulderVolumeRight", m.shoulderVolume[0]);
    optionalNumber(json, "shoulderVolumeLeft", m.shoulderVolume[1]);
    optionalNumber(json, "exposedEyeball", m.exposedEyeball);
    optionalNumber(json, "invertedTriangles", m.invertedTriangles);
    optionalNumber(json, "headHeight", m.headHeight);
    optionalNumber(json, "hipsHeight", m.hipsHeight);
    json.key("gazeYaw").value(m.gazeYaw).key("gazePitch").value(m.gazePitch);
    json.key("blink").value(m.blink).endObject();
    if (m.lipGap) lipMax = std::max(lipMax, *m.lipGap);
    for (const auto& offset : m.eyeballOffset)
      if (offset) eyeMax = std::max(eyeMax, *offset);
    for (const auto& volume : m.shoulderVolume)
      if (volume) shoulderMin = std::min(shoulderMin.value_or(*volume), *volume);
    if (m.invertedTriangles) invertedMax = std::max(invertedMax.value_or(0), *m.invertedTriangles);
    if (m.exposedEyeball) exposedMax = std::max(exposedMax.value_or(0), *m.exposedEyeball);
    if (m.headHeight && m.hipsHeight && restHeadAboveHips_ > 0.0f)
      uprightMin = std::min(uprightMin.value_or(1e9f), (*m.headHeight - *m.hipsHeight) / restHeadAboveHips_);
  }
  json.endArray().key("blinks").beginArray();
  std::size_t blinks = 0;
  const double first = frames_.empty() ? 0.0 : frames_.front().time, last = frames_.empty() ? 0.0 : frames_.back().time;
  for (const Blink& b : planned) {
    if (b.end() < first || b.start > last) continue;
    ++blinks;
    json.beginObject().key("start").value(b.start).key("end").value(b.end()).endObject();
  }
  json.endArray().key("summary").beginObject().key("frames").value(frames_.size()).key("blinks").value(blinks);
  json.key("blinksPerMinute").value(last > first ? 60.0 * double(blinks) / (last - first) : 0.0);
  json.key("widestLipGap").value(lipMax).key("worstEyeballOffset").value(eyeMax);
  optionalNumber(json, "smallestShoulderVolume", shoulderMin);
  optionalNumber(json, "mostExposedEyeball", exposedMax);
  optionalNumber(json, "mostInvertedTriangles", invertedMax);
  // 1 standing as at rest, about 0 lying down, below 0 upside down (the least over the frames).
  optionalNumber(json, "leastUpright", uprightMin);
  json.endObject().endObject();
  return json.text();
}

}  // namespace avatara::player
