#include "runtime/player/accessory_dynamics.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/body/rig.h"
#include "runtime/geometry/segment.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::player {

AccessoryDynamics::AccessoryDynamics(const model::Avatar& avatar) : rig_(avatar.rig()) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  float reach = 0.0f;
  for (const model::Part& part : avatar.parts)
    for (const model::DynamicMesh& d : part.motion.dynamics) {
      const auto mesh = avatar.meshIndex(d.mesh);
      if (!mesh || d.particles.empty()) continue;
      Simulated s;
      s.mesh = *mesh;
      s.definition = &d;
      s.system = physics::MassSpring(d.particles, d.isStatic, d.springs, d.parameters);
      if (rig_)
        for (const body::RigidAttachment& a : rig_->attachments)
          if (a.mesh == d.mesh) s.joint = a.joint;
      for (const glm::vec3& p : d.particles) lo = glm::min(lo, p), hi = glm::max(hi, p);
      for (const physics::Spring& spring : d.springs) reach = std::max(reach, spring.rest);
      simulated_.push_back(std::move(s));
    }
  if (simulated_.empty() || !rig_) return;
  // Colliders: for each joint, the skin it moves most, as a capsule from the joint to its child
  // (the median distance of that skin from the bone); kept if it lies near the dynamic meshes.
  const model::MeshInstance* skin = avatar.findMesh(rig_->mesh);
  if (!skin) return;
  const body::Skeleton& skeleton = rig_->skeleton;
  std::vector<glm::vec3> rest(skeleton.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j) rest[j] = glm::vec3(glm::inverse(rig_->inverseBind[j])[3]);
  std::vector<std::vector<float>> distances(skeleton.size());
  std::vector<int> child(skeleton.size(), -1);
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const int p = skeleton.joints[j].parent;
    if (p >= 0 && child[std::size_t(p)] < 0) child[std::size_t(p)] = int(j);
  }
  const float margin = 0.08f / std::max(avatar.metresPerUnit, 1e-6f) + 12.0f * reach;
  for (std::uint32_t v = 0; v < skin->mesh.vertexCount(); ++v) {
    const glm::vec3& p = skin->mesh.positions[v];
    if (glm::any(glm::lessThan(p, lo - margin)) || glm::any(glm::greaterThan(p, hi + margin))) continue;
    const auto influences = rig_->weights.of(v);
    const auto strongest = std::max_element(influences.begin(), influences.end(),
                                            [](const body::Influence& a, const body::Influence& b) { return a.weight < b.weight; });
    if (strongest == influences.end() || strongest->weight < 0.5f) continue;
    const std::size_t j = strongest->joint;
    const glm::vec3 b = child[j] >= 0 ? rest[std::size_t(child[j])] : rest[j];
    distances[j].push_back(geometry::distanceToSegment(p, rest[j], b));
  }
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    auto& d = distances[j];
    if (d.size() < 12) continue;
    std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
    glm::vec3 b = child[j] >= 0 ? rest[std::size_t(child[j])] : rest[j];
    const float radius = d[d.size() / 2];
    // The capsule's cap ends at the bone's tip, not a radius beyond it (the top of the head is
    // the head bone's end: a capsule past it would lift the hair off the crown).
    const float length = glm::distance(rest[j], b);
    if (length > 1e-6f) b = rest[j] + (b - rest[j]) * (std::max(0.0f, length - radius) / length);
    bones_.push_back({j, rest[j], b, radius});
  }
}

void AccessoryDynamics::posedColliders(std::span<const glm::mat4> joints) {
  colliders_.clear();
  for (const Bone& bone : bones_) {
    const glm::mat4 m = joints.empty() ? glm::mat4(1.0f) : joints[bone.joint] * rig_->inverseBind[bone.joint];
    colliders_.push_back({glm::vec3(m * glm::vec4(bone.a, 1.0f)), glm::vec3(m * glm::vec4(bone.b, 1.0f)), bone.radius});
  }
}

void AccessoryDynamics::carry(Simulated& s, const model::AvatarFrame& frame, std::span<const glm::mat4> joints) {
  // A particle sits between the vertices that follow it: their mean, as carried.
  const auto& positions = frame.meshes[s.mesh].positions;
  s.carried.assign(s.definition->particles.size(), glm::vec3(0.0f));
  s.followers.assign(s.carried.size(), 0.0f);
  for (std::size_t v = 0; v < positions.size() && v < s.definition->particleOf.size(); ++v) {
    s.carried[s.definition->particleOf[v]] += positions[v];
    s.followers[s.definition->particleOf[v]] += 1.0f;
  }
  for (std::size_t i = 0; i < s.carried.size(); ++i)
    if (s.followers[i] > 0.0f) s.carried[i] /= s.followers[i];
  // The shape pulled toward: the grown shape, carried as the mesh is (static particles have no
  // offset worth speaking of: they are not pulled, they are placed).
  s.targets = s.carried;
  const auto& offsets = s.definition->shapeOffsets;
  if (offsets.empty()) return;
  const glm::mat3 turn = s.joint && !joints.empty() ? glm::mat3(joints[*s.joint] * rig_->inverseBind[*s.joint]) : glm::mat3(1.0f);
  for (std::size_t i = 0; i < s.targets.size() && i < offsets.size(); ++i)
    if (!s.definition->isStatic[i]) s.targets[i] += turn * offsets[i];
}

void AccessoryDynamics::update(double t, std::span<const glm::mat4> joints, model::AvatarFrame& frame) {
  if (simulated_.empty()) return;
  posedColliders(joints);
  const double dt = t - last_;
  const bool fresh = !started_ || dt < 0.0 || dt > kLongestStep;
  for (Simulated& s : simulated_) {
    carry(s, frame, joints);
    s.system.setTargets(s.targets);
    if (fresh) {
      // From the pose as carried, settled under gravity for a moment with the skeleton still.
      s.system.reset(s.carried);
      s.system.step(kSettle, colliders_);
    } else {
      s.system.step(dt, colliders_);
    }
    // Each vertex keeps its offset from its particle, as carried.
    auto& positions = frame.meshes[s.mesh].positions;
    const auto& simulated = s.system.positions();
    for (std::size_t v = 0; v < positions.size() && v < s.definition->particleOf.size(); ++v) {
      const std::uint32_t p = s.definition->particleOf[v];
      positions[v] += simulated[p] - s.carried[p];
    }
  }
  last_ = t;
  started_ = true;
}

}  // namespace avatara::player
