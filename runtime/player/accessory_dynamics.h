// The avatar's hair and cloth in motion: each dynamic mesh of the description (model::
// DynamicMesh) simulated by the mass-spring model (runtime/physics) frame after frame. The
// evaluator has put the mesh where the skeleton carries it rigidly; the static section stays
// there, the dynamic one follows under gravity, springs and collisions with capsules fitted to
// the skin around the bones nearby (head, neck, shoulders, chest). A player owns one: time runs
// forward from frame to frame; a jump back or far ahead starts afresh, with the hair settled
// for a moment in the pose of that frame, so any frame can still be asked for.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "runtime/physics/mass_spring.h"
#include "runtime/fwd.h"

namespace avatara::player {

class AccessoryDynamics {
 public:
  explicit AccessoryDynamics(const model::Avatar& avatar);
  bool empty() const { return simulated_.empty(); }

  // `joints`: the rig's model-space transforms of this frame (empty: the rest pose).
  void update(double t, std::span<const glm::mat4> joints, model::AvatarFrame& frame);

  // The colliders of the last update, in model space (for tests and drawing).
  const std::vector<physics::Capsule>& colliders() const { return colliders_; }
  // The simulated particles of dynamic mesh `i` (in description order).
  const physics::MassSpring& system(std::size_t i) const { return simulated_[i].system; }
  std::size_t size() const { return simulated_.size(); }

  // How long before a frame the hair is settled when time jumps (seconds).
  static constexpr double kSettle = 0.8;
  static constexpr double kLongestStep = 0.25;

 private:
  struct Simulated {
    std::size_t mesh = 0;  // in the frame
    const model::DynamicMesh* definition = nullptr;
    physics::MassSpring system;
    std::vector<glm::vec3> carried;  // particles where the skeleton carries them this frame
    std::vector<float> followers;    // vertices per particle (kept: a frame allocates nothing)
    std::vector<glm::vec3> targets;  // the carried shape the dynamic particles are pulled toward
    std::optional<std::size_t> joint;  // the rig joint that carries the mesh (its <attach>)
  };
  struct Bone {
    std::size_t joint = 0;
    glm::vec3 a{0.0f}, b{0.0f};  // rest ends
    float radius = 0.0f;
  };
  void carry(Simulated& s, const model::AvatarFrame& frame, std::span<const glm::mat4> joints);
  void posedColliders(std::span<const glm::mat4> joints);

  const body::Rig* rig_ = nullptr;
  std::vector<Simulated> simulated_;
  std::vector<Bone> bones_;
  std::vector<physics::Capsule> colliders_;
  double last_ = 0.0;
  bool started_ = false;
};

}  // namespace avatara::player
