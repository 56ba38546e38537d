// The paper's mass-spring model for hair and cloth (section 4.2: "mass-spring physics model can
// be partitioned into static and dynamic sections for hair and cloth to accelerate FPS"), as
// position-based dynamics with compliant springs (XPBD: Macklin, Müller and Chentanez 2016):
// particles joined by structural, shear and bending springs, integrated by Verlet at a fixed
// substep whatever the frame rate, with gravity, damping and collision against the body's
// capsules. Static particles are not simulated: each frame they are put where the skeleton
// carries them (the roots of the hair, the collar of a scarf), moving smoothly across the
// frame's substeps; dynamic ones follow. A system whose dynamic particles have come to rest, and
// whose static ones do not move, sleeps and costs nothing until something moves.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace avatara::physics {

struct Capsule {
  glm::vec3 a{0.0f}, b{0.0f};  // the segment's ends (equal for a sphere)
  float radius = 0.0f;
};

enum class SpringKind : std::uint8_t { Structural, Shear, Bending };

struct Spring {
  std::uint32_t i = 0, j = 0;
  float rest = 0.0f;
  SpringKind kind = SpringKind::Structural;
};

struct MassSpringParameters {
  float substep = 1.0f / 240.0f;  // seconds; the frame's time is cut into these
  int iterations = 6;             // constraint passes per substep (a hanging chain stretches < 2 %)
  // Compliance (inverse stiffness, m/N) per kind: 0 is rigid.
  float structuralCompliance = 0.0f, shearCompliance = 1e-5f, bendingCompliance = 1e-3f;
  float damping = 0.02f;          // share of the velocity lost per substep
  glm::vec3 gravity{0.0f, -9.81f, 0.0f};  // m/s², in the avatar's units per second² (scale by metresPerUnit⁻¹)
  float collisionMargin = 0.002f; // kept between a particle and a capsule's surface
  // Collide after every constraint pass, not once a substep: cloth a moving arm sweeps through
  // then settles between its springs and the arm instead of being split by it (at the passes' cost).
  bool collideEveryPass = false;
  // A dynamic particle's pull toward where the skeleton would carry it (its target), as the
  // compliance of a spring of zero length: what keeps a hairstyle's shape while its ends swing.
  // Negative: no pull (cloth that only hangs).
  float shapeCompliance = -1.0f;
  float sleepSpeed = 1e-4f;       // below this (units/s) for sleepAfter seconds, the system sleeps
  float sleepAfter = 0.5f;
};

class MassSpring {
 public:
  MassSpring() = default;
  // `isStatic[i]`: particle i is placed, not simulated.
  MassSpring(std::vector<glm::vec3> rest, std::vector<bool> isStatic, std::vector<Spring> springs, MassSpringParameters parameters = {});

  // Where the skeleton carries every particle at the end of the next step: the static ones are
  // put there, the dynamic ones are pulled toward it if shapeCompliance says so. Until the first
  // call they stay where they were.
  void setTargets(std::span<const glm::vec3> targets);
  // Advances by `seconds` (whole substeps; the remainder is carried to the next call).
  void step(double seconds, std::span<const Capsule> colliders);
  // Back to `positions` at rest (velocities zero): a player that jumps in time starts afresh.
  void reset(std::span<const glm::vec3> positions);

  const std::vector<glm::vec3>& positions() const { return position_; }
  std::size_t size() const { return position_.size(); }
  const std::vector<Spring>& springs() const { return springs_; }
  bool asleep() const { return asleep_; }
  std::uint64_t substepsRun() const { return substepsRun_; }

  // Kinetic energy of the dynamic particles (unit mass each), for tests of stability.
  double kineticEnergy() const;
  // How far the springs are from their rest lengths, the largest relative stretch.
  double worstStretch() const;

 private:
  void substep(float h, float blend, std::span<const Capsule> colliders);
  void collide(std::span<const Capsule> colliders);

  MassSpringParameters p_;
  std::vector<glm::vec3> position_, previous_, staticFrom_, staticTo_;
  std::vector<float> inverseMass_;
  std::vector<std::uint32_t> dynamic_, static_;
  std::vector<Spring> springs_;
  // The springs with a simulated end, with what a pass needs of each at hand: its ends'
  // inverse masses, its compliance over the substep squared, and 1 / (w_i + w_j + α), so a
  // pass reads one record per spring and divides once instead of twice.
  struct Active {
    std::uint32_t i, j;
    float rest, wi, wj, alpha, inverse;
  };
  std::vector<Active> active_;
  std::vector<float> lambda_;  // per active spring
  double carried_ = 0.0;
  float still_ = 0.0f;
  bool asleep_ = false;
  std::uint64_t substepsRun_ = 0;
};

// Springs for a mesh of triangles: a structural spring along every edge, a shear spring across
// every quad two triangles make (the far corners), and a bending spring across every pair of
// edges in line (a→b→c along a strand, made from the structural springs sharing a particle and
// nearly straight at rest).
std::vector<Spring> springsForMesh(std::span<const glm::vec3> rest, std::span<const std::uint32_t> triangleCorners);

// The point of a capsule's surface nearest `p`, pushed out by `margin`, if `p` is inside.
bool pushOutOfCapsule(glm::vec3& p, const Capsule& c, float margin);

}  // namespace avatara::physics
