#include "runtime/physics/mass_spring.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <glm/geometric.hpp>

#include "runtime/geometry/segment.h"

namespace avatara::physics {

MassSpring::MassSpring(std::vector<glm::vec3> rest, std::vector<bool> isStatic, std::vector<Spring> springs, MassSpringParameters parameters)
    : p_(parameters), position_(std::move(rest)), springs_(std::move(springs)) {
  previous_ = position_;
  staticFrom_ = position_;
  staticTo_ = position_;
  inverseMass_.assign(position_.size(), 1.0f);
  for (std::uint32_t i = 0; i < position_.size(); ++i) {
    const bool fixed = i < isStatic.size() && isStatic[i];
    inverseMass_[i] = fixed ? 0.0f : 1.0f;
    (fixed ? static_ : dynamic_).push_back(i);
  }
  // A spring between two carried particles can do nothing: the passes skip it (a scarf's band,
  // the carried share of every strand).
  const float h2 = p_.substep * p_.substep;
  const float alphas[3] = {p_.structuralCompliance / h2, p_.shearCompliance / h2, p_.bendingCompliance / h2};
  for (const Spring& spring : springs_) {
    const float wi = inverseMass_[spring.i], wj = inverseMass_[spring.j];
    if (wi + wj <= 0.0f) continue;
    const float alpha = alphas[int(spring.kind)];
    active_.push_back({spring.i, spring.j, spring.rest, wi, wj, alpha, 1.0f / (wi + wj + alpha)});
  }
  // Gauss-Seidel passes in waves: each spring's wave is one past the last wave that touched
  // either of its particles, and the passes go wave by wave. Springs of one wave share no
  // particle, so the processor overlaps them (a strand's springs form a chain, one at a time,
  // but the next spring in the order is now another strand's). Every spring still meets its
  // particles after the springs before it in the given order and before those after it, so
  // the motion is the same to the bit.
  std::vector<std::uint32_t> particleWave(position_.size(), 0), wave(active_.size());
  for (std::size_t s = 0; s < active_.size(); ++s) {
    wave[s] = 1 + std::max(particleWave[active_[s].i], particleWave[active_[s].j]);
    particleWave[active_[s].i] = particleWave[active_[s].j] = wave[s];
  }
  std::vector<std::uint32_t> order(active_.size());
  for (std::uint32_t s = 0; s < order.size(); ++s) order[s] = s;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return wave[a] < wave[b]; });
  std::vector<Active> waved;
  waved.reserve(active_.size());
  for (std::uint32_t s : order) waved.push_back(active_[s]);
  active_ = std::move(waved);
  lambda_.assign(active_.size(), 0.0f);
}

void MassSpring::setTargets(std::span<const glm::vec3> targets) {
  float moved = 0.0f;
  const bool goals = p_.shapeCompliance >= 0.0f;
  for (std::uint32_t i = 0; i < position_.size() && i < targets.size(); ++i) {
    if (inverseMass_[i] != 0.0f && !goals) continue;
    moved = std::max(moved, glm::distance(targets[i], staticFrom_[i]));
    staticTo_[i] = targets[i];
  }
  // Something the hair hangs from moved: it wakes.
  if (moved > 1e-7f) {
    asleep_ = false;
    still_ = 0.0f;
  }
}

void MassSpring::reset(std::span<const glm::vec3> positions) {
  for (std::size_t i = 0; i < position_.size() && i < positions.size(); ++i) position_[i] = positions[i];
  previous_ = position_;
  staticFrom_ = position_;
  staticTo_ = position_;
  carried_ = 0.0;
  still_ = 0.0f;
  asleep_ = false;
}

void MassSpring::step(double seconds, std::span<const Capsule> colliders) {
  const double h = p_.substep;
  carried_ += std::max(0.0, seconds);
  const int n = int(std::floor(carried_ / h + 1e-9));
  carried_ -= n * h;
  if (n <= 0) return;
  if (asleep_) {
    staticFrom_ = staticTo_;
    return;
  }
  for (int k = 0; k < n; ++k) substep(float(h), float(k + 1) / float(n), colliders);
  staticFrom_ = staticTo_;
}

void MassSpring::substep(float h, float blend, std::span<const Capsule> colliders) {
  ++substepsRun_;
  for (std::uint32_t i : static_) {
    position_[i] = staticFrom_[i] + (staticTo_[i] - staticFrom_[i]) * blend;
    previous_[i] = position_[i];
  }
  const glm::vec3 fall = p_.gravity * (h * h);
  const float keep = 1.0f - p_.damping;
  for (std::uint32_t i : dynamic_) {
    const glm::vec3 velocity = (position_[i] - previous_[i]) * keep;
    previous_[i] = position_[i];
    position_[i] += velocity + fall;
  }
  std::fill(lambda_.begin(), lambda_.end(), 0.0f);
  const float h2 = h * h;
  glm::vec3* position = position_.data();
  float* lambda = lambda_.data();
  for (int iteration = 0; iteration < p_.iterations; ++iteration) {
    for (std::size_t s = 0; s < active_.size(); ++s) {
      const Active& spring = active_[s];
      const glm::vec3 d = position[spring.i] - position[spring.j];
      const float length = glm::length(d);
      if (length < 1e-9f) continue;
      const float c = length - spring.rest;
      const float dl = (-c - spring.alpha * lambda[s]) * spring.inverse;
      lambda[s] += dl;
      const glm::vec3 push = d * (dl / length);
      position[spring.i] += spring.wi * push;
      position[spring.j] -= spring.wj * push;
    }
    if (p_.shapeCompliance >= 0.0f) {
      // Toward the shape the skeleton carries (a zero-length spring to the target).
      const float share = 1.0f / (1.0f + p_.shapeCompliance / h2);
      for (std::uint32_t i : dynamic_) {
        const glm::vec3 goal = staticFrom_[i] + (staticTo_[i] - staticFrom_[i]) * blend;
        position_[i] += (goal - position_[i]) * (share / float(p_.iterations));
      }
    }
    if (p_.collideEveryPass && iteration + 1 < p_.iterations) collide(colliders);
  }
  // Collisions after the springs, the last word: nothing ends a substep inside.
  collide(colliders);
  // Rest: every dynamic particle slower than sleepSpeed for sleepAfter seconds.
  float fastest = 0.0f;  // squared, per substep
  for (std::uint32_t i : dynamic_) {
    const glm::vec3 moved = position_[i] - previous_[i];
    fastest = std::max(fastest, glm::dot(moved, moved));
  }
  const float limit = p_.sleepSpeed * h;
  still_ = fastest < limit * limit ? still_ + h : 0.0f;
  if (still_ >= p_.sleepAfter) {
    asleep_ = true;
    previous_ = position_;
  }
}

void MassSpring::collide(std::span<const Capsule> colliders) {
  // Capsule by capsule: its box is found once and each particle tested against it in a tight
  // loop; most particles lie outside most capsules' boxes. Each particle still meets the
  // capsules in their order, so the result is the particle-by-particle loop's to the bit.
  // A capsule whose box misses the particles' box is passed over whole (a hair's particles
  // are nowhere near the legs). Pushes move particles, by at most the pushing capsule's reach,
  // so the particles' box is widened by the sum of those reaches as the pass goes: skipping
  // stays exact.
  if (dynamic_.empty()) return;
  glm::vec3 low = position_[dynamic_.front()], high = low;
  for (std::uint32_t i : dynamic_) low = glm::min(low, position_[i]), high = glm::max(high, position_[i]);
  float moved = 0.0f;
  const float margin = p_.collisionMargin;
  for (const Capsule& c : colliders) {
    const float limit = c.radius + margin;
    const glm::vec3 lo = glm::min(c.a, c.b) - limit, hi = glm::max(c.a, c.b) + limit;
    const glm::vec3 reachLow = low - moved, reachHigh = high + moved;
    if (hi.x < reachLow.x || hi.y < reachLow.y || hi.z < reachLow.z || lo.x > reachHigh.x || lo.y > reachHigh.y || lo.z > reachHigh.z)
      continue;
    bool pushed = false;
    for (std::uint32_t i : dynamic_) {
      glm::vec3& p = position_[i];
      if (p.x < lo.x || p.y < lo.y || p.z < lo.z || p.x > hi.x || p.y > hi.y || p.z > hi.z) continue;
      pushed |= pushOutOfCapsule(p, c, margin);
    }
    if (pushed) moved += limit;
  }
}

double MassSpring::kineticEnergy() const {
  const double h = p_.substep;
  double e = 0.0;
  for (std::uint32_t i : dynamic_) {
    const glm::vec3 v = (position_[i] - previous_[i]) / float(h);
    e += 0.5 * double(glm::dot(v, v));
  }
  return e;
}

double MassSpring::worstStretch() const {
  double worst = 0.0;
  for (const Spring& s : springs_)
    if (s.kind == SpringKind::Structural && s.rest > 0.0f)
      worst = std::max(worst, std::fabs(double(glm::distance(position_[s.i], position_[s.j])) / s.rest - 1.0));
  return worst;
}

bool pushOutOfCapsule(glm::vec3& p, const Capsule& c, float margin) {
  // Far from the capsule's bounding box: not inside (most particles, most capsules).
  const float limit = c.radius + margin;
  const glm::vec3 lo = glm::min(c.a, c.b) - limit, hi = glm::max(c.a, c.b) + limit;
  if (p.x < lo.x || p.y < lo.y || p.z < lo.z || p.x > hi.x || p.y > hi.y || p.z > hi.z) return false;
  const glm::vec3 ab = c.b - c.a;
  const float length2 = glm::dot(ab, ab);
  const glm::vec3 nearest = geometry::nearestOnSegment(p, c.a, c.b);
  const glm::vec3 d = p - nearest;
  const float distance = glm::length(d);
  if (distance >= limit) return false;
  // On the axis itself: out along any direction perpendicular to it (up, unless it is vertical).
  glm::vec3 out = distance > 1e-9f ? d / distance : glm::vec3(0.0f, 1.0f, 0.0f);
  if (distance <= 1e-9f && length2 > 0.0f && std::fabs(glm::dot(glm::normalize(ab), out)) > 0.9f) out = glm::vec3(0.0f, 0.0f, 1.0f);
  p = nearest + out * limit;
  return true;
}

std::vector<Spring> springsForMesh(std::span<const glm::vec3> rest, std::span<const std::uint32_t> corners) {
  std::vector<Spring> springs;
  const auto length = [&](std::uint32_t a, std::uint32_t b) { return glm::distance(rest[a], rest[b]); };
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> opposite;  // edge → the third corners
  for (std::size_t t = 0; t + 2 < corners.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = corners[t + std::size_t(k)], b = corners[t + std::size_t((k + 1) % 3)];
      const std::uint32_t c = corners[t + std::size_t((k + 2) % 3)];
      if (a > b) std::swap(a, b);
      edges.insert({a, b});
      opposite[{a, b}].push_back(c);
    }
  std::vector<std::vector<std::uint32_t>> neighbours(rest.size());
  for (const auto& [a, b] : edges) {
    springs.push_back({a, b, length(a, b), SpringKind::Structural});
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }
  // Across each pair of triangles sharing an edge: the far corners (a quad's other diagonal).
  std::set<std::pair<std::uint32_t, std::uint32_t>> made = edges;
  for (const auto& [edge, thirds] : opposite)
    for (std::size_t x = 0; x < thirds.size(); ++x)
      for (std::size_t y = x + 1; y < thirds.size(); ++y) {
        std::uint32_t a = thirds[x], b = thirds[y];
        if (a > b) std::swap(a, b);
        if (a != b && made.insert({a, b}).second) springs.push_back({a, b, length(a, b), SpringKind::Shear});
      }
  // Over each particle, between neighbours nearly in line with it: what keeps a strand or a
  // cloth's row from folding.
  for (std::uint32_t b = 0; b < rest.size(); ++b)
    for (std::size_t x = 0; x < neighbours[b].size(); ++x)
      for (std::size_t y = x + 1; y < neighbours[b].size(); ++y) {
        std::uint32_t a = neighbours[b][x], c = neighbours[b][y];
        const glm::vec3 ba = rest[a] - rest[b], bc = rest[c] - rest[b];
        const float la = glm::length(ba), lc = glm::length(bc);
        if (la < 1e-9f || lc < 1e-9f || glm::dot(ba, bc) / (la * lc) > -0.9f) continue;
        if (a > c) std::swap(a, c);
        if (made.insert({a, c}).second) springs.push_back({a, c, length(a, c), SpringKind::Bending});
      }
  return springs;
}

}  // namespace avatara::physics
