// Region shapes: inside is weight 1, the falloff band fades to 0, groups intersect and unite.
#include <QtTest>

#include "runtime/model/region.h"

using namespace avatara::model;

namespace {

RegionShape sphere(glm::vec3 c, float r, float falloff = 0.0f) {
  RegionShape s;
  s.kind = RegionShape::Kind::Sphere;
  s.a = c;
  s.radius = r;
  s.falloff = falloff;
  return s;
}

RegionShape halfSpace(glm::vec3 point, glm::vec3 normal) {
  RegionShape s;
  s.kind = RegionShape::Kind::HalfSpace;
  s.a = point;
  s.b = normal;
  return s;
}

}  // namespace

class TestRegion : public QObject {
  Q_OBJECT
 private slots:
  void sphereWithFalloff() {
    const RegionShape s = sphere({0, 0, 0}, 1.0f, 0.5f);
    QCOMPARE(s.weight({0.5f, 0, 0}, {}, 0), 1.0f);
    QCOMPARE(s.weight({1.0f, 0, 0}, {}, 0), 1.0f);
    const float mid = s.weight({1.25f, 0, 0}, {}, 0);
    QVERIFY(mid > 0.4f && mid < 0.6f);
    QVERIFY(s.weight({1.1f, 0, 0}, {}, 0) > mid);  // falls monotonically
    QCOMPARE(s.weight({1.5f, 0, 0}, {}, 0), 0.0f);
  }

  void boxDistanceIsExactOutside() {
    RegionShape box;
    box.kind = RegionShape::Kind::Box;
    box.a = {0, 0, 0};
    box.b = {1, 1, 1};
    QCOMPARE(box.distance({2, 0.5f, 0.5f}), 1.0f);
    QCOMPARE(box.distance({0.5f, 0.5f, 0.5f}), -0.5f);
    QVERIFY(qFuzzyCompare(box.distance({2, 2, 0.5f}), std::sqrt(2.0f)));
  }

  void groupIsIntersectionDefinitionIsUnionMinusExclude() {
    // Points along x; include = (sphere at 0 r 2 ∩ x ≤ 1) ∪ sphere at 5 r 0.5; exclude x=−1.
    std::vector<glm::vec3> points = {{-1, 0, 0}, {0, 0, 0}, {1.5f, 0, 0}, {5, 0, 0}, {3, 0, 0}};
    RegionDefinition definition;
    definition.include.push_back(RegionGroup{{sphere({0, 0, 0}, 2.0f), halfSpace({1, 0, 0}, {1, 0, 0})}});
    definition.include.push_back(RegionGroup{{sphere({5, 0, 0}, 0.5f)}});
    definition.exclude.push_back(RegionGroup{{sphere({-1, 0, 0}, 0.1f)}});
    const Region region = selectRegion(definition, points, {});
    QCOMPARE(region.vertices, (std::vector<std::uint32_t>{1, 3}));
    QVERIFY(region.contains(3));
    QVERIFY(!region.contains(2));
    QCOMPARE(region.weightOf(1), 1.0f);
    QCOMPARE(region.weightOf(4), 0.0f);
  }

  void explicitVertexList() {
    RegionShape list;
    list.kind = RegionShape::Kind::Vertices;
    list.vertices = {2, 4};
    RegionDefinition definition;
    definition.include.push_back(RegionGroup{{list}});
    const std::vector<glm::vec3> points(6, glm::vec3(0.0f));
    QCOMPARE(selectRegion(definition, points, {}).vertices, (std::vector<std::uint32_t>{2, 4}));
  }
};

QTEST_APPLESS_MAIN(TestRegion)
#include "test_region.moc"
