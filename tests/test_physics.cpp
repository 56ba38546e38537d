// The mass-spring model of hair and cloth (runtime/physics): a strand hung from a static root
// falls, hangs at its length and comes to rest; static particles are exactly where the skeleton
// puts them; energy does not grow at rest over a minute; no particle stays inside a collider;
// the same inputs give the same motion bit for bit, at any frame rate; a resting system sleeps
// and wakes when what it hangs from moves.
#include <QtTest>

#include <set>

#include <glm/geometric.hpp>

#include "runtime/physics/mass_spring.h"

using namespace avatara;
using namespace avatara::physics;

namespace {

// A strand of `n` particles, 2 cm apart, out along +x from a static root at the origin, as
// ribbon triangles would make it: consecutive particles joined, with bending springs.
MassSpring strand(int n, MassSpringParameters parameters = {}) {
  std::vector<glm::vec3> rest;
  std::vector<bool> fixed;
  for (int i = 0; i < n; ++i) {
    rest.push_back({0.02f * float(i), 0.0f, 0.0f});
    fixed.push_back(i == 0);
  }
  std::vector<Spring> springs;
  for (int i = 0; i + 1 < n; ++i) springs.push_back({std::uint32_t(i), std::uint32_t(i + 1), 0.02f, SpringKind::Structural});
  for (int i = 0; i + 2 < n; ++i) springs.push_back({std::uint32_t(i), std::uint32_t(i + 2), 0.04f, SpringKind::Bending});
  return MassSpring(std::move(rest), std::move(fixed), std::move(springs), parameters);
}

// A square of cloth, `n` × `n` particles 2 cm apart, flat at height y, as two triangles a quad.
std::pair<std::vector<glm::vec3>, std::vector<std::uint32_t>> clothGrid(int n, float y) {
  std::vector<glm::vec3> rest;
  std::vector<std::uint32_t> corners;
  const float half = 0.01f * float(n - 1);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) rest.push_back({0.02f * float(c) - half, y, 0.02f * float(r) - half});
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      const auto at = [&](int rr, int cc) { return std::uint32_t(rr * n + cc); };
      corners.insert(corners.end(), {at(r, c), at(r, c + 1), at(r + 1, c + 1), at(r, c), at(r + 1, c + 1), at(r + 1, c)});
    }
  return {rest, corners};
}

}  // namespace

class PhysicsTest : public QObject {
  Q_OBJECT

 private slots:
  void aStrandHangsAtItsLengthAndComesToRest() {
    MassSpring s = strand(11);
    for (int f = 0; f < 30 * 8; ++f) s.step(1.0 / 30.0, {});
    const glm::vec3 tip = s.positions().back();
    // Hanging: the tip straight below the root, the strand at its length (20 cm).
    QVERIFY2(tip.y < -0.19f, qPrintable(QString::number(tip.y)));
    QVERIFY(std::fabs(tip.x) < 0.02f);
    // Position-based springs stretch a little under a hanging chain's weight.
    QVERIFY2(s.worstStretch() < 0.02, qPrintable(QString::number(s.worstStretch())));
    QVERIFY(s.kineticEnergy() < 1e-6);
    QVERIFY(s.asleep());
  }

  void staticParticlesAreExactlyWhereTheyArePut() {
    MassSpring s = strand(8);
    std::vector<glm::vec3> targets(s.size());
    for (int f = 0; f < 120; ++f) {
      const float t = float(f) / 30.0f;
      targets[0] = {0.1f * std::sin(3.0f * t), 0.05f * std::cos(2.0f * t), 0.02f * t};
      s.setTargets(targets);
      s.step(1.0 / 30.0, {});
      QVERIFY(glm::distance(s.positions()[0], targets[0]) < 1e-6f);
    }
    // The free end lags: it is not where a rigid strand would put it.
    QVERIFY(glm::distance(s.positions().back() - s.positions()[0], glm::vec3(0.14f, 0, 0)) > 0.01f);
  }

  void energyDoesNotGrowAtRest() {
    MassSpringParameters p;
    p.sleepSpeed = 0.0f;  // kept awake: the integration itself must stay still
    MassSpring s = strand(16, p);
    auto [rest, corners] = clothGrid(8, 0.0f);
    std::vector<bool> pinned(rest.size(), false);
    for (int c = 0; c < 8; ++c) pinned[std::size_t(c)] = true;  // one edge held
    MassSpring cloth(rest, pinned, springsForMesh(rest, corners), p);
    double earlier = 0, later = 0;
    for (int f = 0; f < 30 * 60; ++f) {
      s.step(1.0 / 30.0, {});
      cloth.step(1.0 / 30.0, {});
      const double e = s.kineticEnergy() + cloth.kineticEnergy();
      if (f >= 30 * 10 && f < 30 * 35) earlier = std::max(earlier, e);
      if (f >= 30 * 35) later = std::max(later, e);
      QVERIFY(std::isfinite(e));
    }
    QVERIFY2(later <= earlier + 1e-9, qPrintable(QString("%1 then %2").arg(earlier).arg(later)));
    QVERIFY2(later < 1e-6, qPrintable(QString::number(later)));
    QVERIFY(cloth.worstStretch() < 0.02);
  }

  // A pass over the capsules skips those whose box misses every particle's, but a push can
  // carry a particle into a capsule it was nowhere near: the skip must still see it, so the
  // pass ends where pushing each particle by every capsule in turn ends.
  void collisionsPassOverFarCapsulesExactly() {
    MassSpringParameters p;
    p.gravity = glm::vec3(0.0f);
    p.damping = 0.0f;
    p.substep = 1.0f / 32.0f;  // exact in binary: one step of it is one substep
    // One particle on the axis of a small capsule, one far away; a second capsule lies just
    // above the first, clear of both particles until the first push lifts the near one into it.
    std::vector<glm::vec3> rest{{0.0f, 0.0f, 0.0f}, {1.0f, -1.0f, 0.0f}};
    MassSpring s(rest, {false, false}, {}, p);
    const std::vector<Capsule> colliders{{{-0.01f, 0.0f, 0.0f}, {0.01f, 0.0f, 0.0f}, 0.05f},
                                         {{0.0f, 0.09f, 0.0f}, {0.0f, 0.09f, 0.0f}, 0.04f}};
    std::vector<glm::vec3> expected = rest;
    for (glm::vec3& q : expected)
      for (const Capsule& c : colliders) pushOutOfCapsule(q, c, p.collisionMargin);
    // The first lifted it to 0.052, into the second, which pushed it back down to its surface.
    QVERIFY(expected[0].y > 0.04f && expected[0].y < 0.05f);
    s.step(1.0 / 32.0, colliders);
    QCOMPARE(s.substepsRun(), std::uint64_t(1));
    QCOMPARE(s.positions()[0], expected[0]);
    QCOMPARE(s.positions()[1], expected[1]);
  }

  void nothingStaysInsideACollider() {
    // A cloth dropped onto a ball, a capsule below it.
    auto [rest, corners] = clothGrid(12, 0.25f);
    MassSpring cloth(rest, std::vector<bool>(rest.size(), false), springsForMesh(rest, corners));
    const std::vector<Capsule> colliders{{{0, 0, 0}, {0, 0, 0}, 0.08f}, {{-0.2f, -0.1f, 0}, {0.2f, -0.1f, 0}, 0.04f}};
    for (int f = 0; f < 30 * 3; ++f) {
      cloth.step(1.0 / 30.0, colliders);
      for (const glm::vec3& p : cloth.positions()) {
        QVERIFY2(glm::length(p) >= 0.08f - 1e-5f, qPrintable(QString("frame %1: %2 m from the ball's centre").arg(f).arg(glm::length(p))));
        const float along = std::clamp(p.x, -0.2f, 0.2f);
        QVERIFY(glm::distance(p, glm::vec3(along, -0.1f, 0)) >= 0.04f - 1e-5f);
      }
      // Half a second in, the middle of the cloth lies on top of the ball.
      if (f == 15) {
        float middle = -1;
        for (const glm::vec3& p : cloth.positions())
          if (std::fabs(p.x) < 0.015f && std::fabs(p.z) < 0.015f) middle = std::max(middle, p.y);
        QVERIFY2(middle > 0.075f && middle < 0.1f, qPrintable(QString::number(middle)));
      }
    }
  }

  void theSameInputsGiveTheSameMotionAtAnyFrameRate() {
    MassSpring a = strand(12), b = strand(12), c = strand(12);
    for (int f = 0; f < 90; ++f) a.step(1.0 / 30.0, {}), b.step(1.0 / 30.0, {});
    for (int f = 0; f < 180; ++f) c.step(1.0 / 60.0, {});
    for (std::size_t i = 0; i < a.size(); ++i) {
      QCOMPARE(a.positions()[i].x, b.positions()[i].x);
      QCOMPARE(a.positions()[i].y, b.positions()[i].y);
      // The substep is fixed: 30 and 60 frames a second run the same substeps.
      QCOMPARE(a.positions()[i].y, c.positions()[i].y);
    }
    QCOMPARE(a.substepsRun(), c.substepsRun());
  }

  void aSystemAtRestSleepsAndWakesWhenMoved() {
    MassSpring s = strand(8);
    for (int f = 0; f < 30 * 8; ++f) s.step(1.0 / 30.0, {});
    QVERIFY(s.asleep());
    const auto ran = s.substepsRun();
    for (int f = 0; f < 30; ++f) s.step(1.0 / 30.0, {});
    QCOMPARE(s.substepsRun(), ran);  // asleep: nothing computed
    std::vector<glm::vec3> targets(s.size());
    targets[0] = {0.05f, 0.0f, 0.0f};
    s.setTargets(targets);
    QVERIFY(!s.asleep());
    s.step(1.0 / 30.0, {});
    QVERIFY(s.substepsRun() > ran);
  }

  void springsForAMeshHaveEveryKind() {
    auto [rest, corners] = clothGrid(4, 0.0f);
    const auto springs = springsForMesh(rest, corners);
    std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
    int kinds[3] = {0, 0, 0};
    for (const Spring& s : springs) {
      QVERIFY(s.rest > 0.0f);
      QVERIFY(pairs.insert({std::min(s.i, s.j), std::max(s.i, s.j)}).second);  // each pair once
      ++kinds[int(s.kind)];
    }
    QCOMPARE(kinds[0], 3 * 4 * 2 + 9);  // every edge: the grid's 24 and the quads' 9 diagonals
    QVERIFY(kinds[1] >= 9);              // the other diagonal of every quad
    // Along each row and column over each inner particle, and along the quads' diagonals (all
    // made the same way, so in line) over the four inner particles.
    QCOMPARE(kinds[2], 2 * 4 * 2 + 4);
  }
};

QTEST_GUILESS_MAIN(PhysicsTest)
#include "test_physics.moc"
