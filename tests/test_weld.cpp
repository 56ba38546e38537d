// Welding corners back to shared positions: what merges and what must stay apart.
#include <QtTest>

#include "runtime/geometry/weld.h"

using avatara::geometry::weldByPosition;

class TestWeld : public QObject {
  Q_OBJECT
 private slots:
  void cubeCornersWeldToEightVertices() {
    // A cube written as 6 quads with their own corners (24 corners, as an importer splitting
    // per face normal hands them out) has 8 real vertices.
    std::vector<glm::vec3> corners;
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& face : faces)
      for (int v : face) corners.emplace_back(float(v & 1), float((v >> 1) & 1), float((v >> 2) & 1));
    const auto welding = weldByPosition(corners);
    QCOMPARE(welding.positions.size(), std::size_t(8));
    QCOMPARE(welding.vertexOf.size(), corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) QCOMPARE(welding.positions[welding.vertexOf[i]], corners[i]);
  }

  void keepsFirstAppearanceOrder() {
    const std::vector<glm::vec3> corners = {{2, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1, 0, 0}};
    const auto welding = weldByPosition(corners);
    QCOMPARE(welding.positions.size(), std::size_t(3));
    QCOMPARE(welding.positions[0].x, 2.0f);
    QCOMPARE(welding.positions[1].x, 1.0f);
    QCOMPARE(welding.positions[2].x, 3.0f);
    QCOMPARE(welding.vertexOf, (std::vector<std::uint32_t>{0, 1, 0, 2, 1}));
  }

  void signedZeroIsOnePlace() {
    const std::vector<glm::vec3> corners = {{0.0f, 1, 0}, {-0.0f, 1, 0}};
    QCOMPARE(weldByPosition(corners).positions.size(), std::size_t(1));
  }

  void nearbyDistinctVerticesStayApart() {
    // The upper and lower lip of a closed mouth lie a hair apart and are different vertices.
    const std::vector<glm::vec3> corners = {{0, 1.4866f, 0.1444f}, {0, 1.4866f, 0.14441f}};
    QCOMPARE(weldByPosition(corners).positions.size(), std::size_t(2));
  }

  void emptyInput() { QVERIFY(weldByPosition({}).positions.empty()); }
};

QTEST_APPLESS_MAIN(TestWeld)
#include "test_weld.moc"
