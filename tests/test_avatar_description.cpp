// Avatar descriptions that are wrong must say where and what: the file, the line, the element
// and what was expected. Each case is a small description written to a temporary folder.
#include <QtTest>

#include <fstream>

#include <glm/geometric.hpp>

#include "test_support.h"

namespace fs = std::filesystem;
using namespace avatara;

namespace {

// A valid description; cases replace one marked piece of it.
const char* const kValid = R"(<?xml version="1.0"?>
<avatar name="t" version="1" units="metre">
  <materials>
    <material id="skin" diffuse="0.8 0.6 0.5" shininess="24"/>
  </materials>
  <part name="body" kind="body">
    <mesh id="skin" src="Collada/human.zae" object="human-base" material="skin"/>
  </part>
  <part name="head" kind="head">
    <region id="head" mesh="skin"><box min="-0.12 1.44 -0.14" max="0.12 1.70 0.22"/></region>
    <landmark name="nose_tip" mesh="skin" near="0 1.517 0.160"/>
  </part>
</avatar>
)";

struct Written {
  QTemporaryDir dir;
  fs::path file;
};

std::unique_ptr<Written> write(const std::string& text) {
  auto w = std::make_unique<Written>();
  w->file = fs::path(w->dir.path().toStdString()) / "avatar.xml";
  std::ofstream(w->file) << text;
  return w;
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const auto at = text.find(from);
  if (at == std::string::npos) qFatal("test text not found: %s", from.c_str());
  return text.replace(at, from.size(), to);
}

}  // namespace

class TestAvatarDescription : public QObject {
  Q_OBJECT
 private slots:
  void validDescriptionLoads() {
    auto w = write(kValid);
    auto avatar = test::loadAvatarFile(w->file.string());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    QCOMPARE(avatar->parts.size(), std::size_t(2));
    QVERIFY(avatar->findRegion("head"));
    QVERIFY(avatar->findLandmark("nose_tip")->vertex.has_value());
  }

  void aGarmentIsAShellOverTheSkin() {
    auto w = write(replaced("material=\"skin\"/>\n  </part>",
                            "material=\"skin\"/>\n    <garment id=\"shirt\" mesh=\"skin\" material=\"skin\" offset=\"0.01\">"
                            "<box min=\"-0.6 0.9 -0.3\" max=\"0.6 1.4 0.3\" falloff=\"0.02\"/></garment>\n  </part>"));
    auto avatar = test::loadAvatarFile(w->file.string());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    const model::MeshInstance* shirt = avatar->findMesh("shirt");
    QVERIFY(shirt && shirt->mesh.triangleCount() > 1000);
    // Every vertex of the shirt lies within the box (its hem drawn in to the half-weight line),
    // and nearly all about the offset from the skin (less where the body folds, at the
    // armpits; a little more at the hem, drawn along an edge between skin vertices).
    const auto& skin = avatar->findMesh("skin")->mesh.positions;
    std::vector<float> distances;
    for (const glm::vec3& p : shirt->mesh.positions) {
      QVERIFY(p.y > 0.9f - 0.03f && p.y < 1.4f + 0.03f);
      float nearest = 1.0f;
      for (const glm::vec3& q : skin) nearest = std::min(nearest, glm::distance(q, p));
      distances.push_back(nearest);
    }
    std::sort(distances.begin(), distances.end());
    const float fifth = distances[distances.size() / 20];  // 95 % lie farther than this
    QVERIFY2(fifth > 0.004f, qPrintable(QString("5 %% of the shirt within %1 m of the skin").arg(fifth)));
    const float median = distances[distances.size() / 2];
    QVERIFY2(median > 0.008f && median < 0.0105f, qPrintable(QString("median %1 m from the skin").arg(median)));
  }

  // A scarf wound round the neck: its band encircles the neck close outside the skin, its two
  // ends hang down the front of the chest, side by side; its band is static, its ends swing.
  void aScarfIsWoundRoundTheNeck() {
    auto w = write(replaced("material=\"skin\"/>\n  </part>",
                            "material=\"skin\"/>\n    <scarf id=\"scarf\" mesh=\"skin\" material=\"skin\" neck=\"0 1.425 0.025\" length=\"0.3\"/>\n  </part>"));
    auto avatar = test::loadAvatarFile(w->file.string());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    const model::MeshInstance* scarf = avatar->findMesh("scarf");
    QVERIFY(scarf);
    const model::DynamicMesh& d = avatar->parts.front().motion.dynamics.front();
    QCOMPARE(d.mesh, std::string("scarf"));
    QCOMPARE(d.particles.size(), scarf->mesh.vertexCount());
    const auto& skin = avatar->findMesh("skin")->mesh.positions;
    int band = 0, ends = 0;
    for (std::size_t v = 0; v < scarf->mesh.vertexCount(); ++v) {
      const glm::vec3 p = scarf->mesh.positions[v];
      float nearest = 1.0f;
      for (const glm::vec3& q : skin) nearest = std::min(nearest, glm::distance(q, p));
      if (p.y > 1.42f) {
        // On the band's upper half: round the neck, off the skin by up to a few offsets (12 mm
        // each), its upper edge tucked against the neck.
        ++band;
        QVERIFY(d.isStatic[v]);
        QVERIFY2(nearest > 0.0005f && nearest < 0.05f, qPrintable(QString("%1 m off the skin").arg(nearest)));
      } else if (p.y < 1.40f) {
        // On an end: in front of the chest, down to 0.3 m under the band.
        ++ends;
        QVERIFY(p.z > 0.08f && p.y > 1.40f - 0.33f && std::abs(p.x) < 0.1f);
      }
    }
    QVERIFY(band >= 28 * 2 && ends >= 2 * 4 * 10);
    QVERIFY(std::count(d.isStatic.begin(), d.isStatic.end(), false) >= 2 * 4 * 10);
  }

  void errorsNameFileLineAndProblem_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("expected");

    QTest::newRow("unknown element")
        << QString::fromStdString(replaced("<landmark name", "<landmrk name")) << 11 << "unknown element <landmrk>";
    QTest::newRow("unknown attribute")
        << QString::fromStdString(replaced("shininess=\"24\"", "shinyness=\"24\"")) << 4 << "unknown attribute 'shinyness'";
    QTest::newRow("attribute not a number")
        << QString::fromStdString(replaced("shininess=\"24\"", "shininess=\"shiny\"")) << 4
        << "attribute 'shininess' must be a finite number up to 1e6 in size, got 'shiny'";
    QTest::newRow("vector with two numbers")
        << QString::fromStdString(replaced("diffuse=\"0.8 0.6 0.5\"", "diffuse=\"0.8 0.6\"")) << 4
        << "attribute 'diffuse' must be three finite numbers";
    QTest::newRow("missing mesh file")
        << QString::fromStdString(replaced("Collada/human.zae", "Collada/nobody.zae")) << 7
        << "data file 'Collada/nobody.zae' not found";
    QTest::newRow("missing object")
        << QString::fromStdString(replaced("object=\"human-base\"", "object=\"torso\"")) << 7 << "has no object 'torso'";
    QTest::newRow("unknown material")
        << QString::fromStdString(replaced("material=\"skin\"/>", "material=\"chrome\"/>")) << 7
        << "no material with id 'chrome'";
    QTest::newRow("hue out of range")
        << QString::fromStdString(replaced("shininess=\"24\"", "shininess=\"24\" hue=\"200\"")) << 4
        << "attribute 'hue' must be in [-180, 180] (degrees)";
    QTest::newRow("grading a mesh that names its material")
        << QString::fromStdString(replaced("material=\"skin\"/>", "material=\"skin\" saturation=\"0.5\"/>")) << 7
        << "give them on that <material>";
    QTest::newRow("region on unknown mesh")
        << QString::fromStdString(replaced("<region id=\"head\" mesh=\"skin\"", "<region id=\"head\" mesh=\"hair\"")) << 10
        << "no mesh with id 'hair'";
    QTest::newRow("region selecting nothing")
        << QString::fromStdString(replaced("min=\"-0.12 1.44 -0.14\" max=\"0.12 1.70 0.22\"", "min=\"5 5 5\" max=\"6 6 6\""))
        << 10 << "selects no vertex";
    QTest::newRow("scarf with no neck")
        << QString::fromStdString(replaced("material=\"skin\"/>\n  </part>",
                                           "material=\"skin\"/>\n    <scarf id=\"scarf\" mesh=\"skin\" material=\"skin\" neck=\"0 3 0\"/>\n  </part>"))
        << 8 << "no neck round the point (0.000000, 3.000000, 0.000000)";
    QTest::newRow("bad part kind")
        << QString::fromStdString(replaced("kind=\"head\"", "kind=\"hat\"")) << 9 << "must be head, body or accessory";
    QTest::newRow("malformed XML")
        << QString::fromStdString(replaced("</part>\n  <part name=\"head\"", "</prt>\n  <part name=\"head\"")) << 8
        << "malformed XML";
    QTest::newRow("wrong root")
        << QString("<?xml version=\"1.0\"?>\n<figure name=\"t\"/>\n") << 2
        << "the root element must be <avatar>";
    QTest::newRow("duplicate mesh id")
        << QString::fromStdString(replaced("<region id=\"head\"",
                                           "<mesh id=\"skin\" src=\"Collada/human.zae\" object=\"human-base\"/>\n    <region id=\"head\""))
        << 10 << "a mesh with id 'skin' already exists";
    const std::string garment = "object=\"human-base\" material=\"skin\"/>\n";
    QTest::newRow("garment offset out of range")
        << QString::fromStdString(replaced(garment, garment + "    <garment id=\"shirt\" mesh=\"skin\" material=\"skin\" offset=\"nan\"><box min=\"-1 1 -1\" max=\"1 1.4 1\"/></garment>\n"))
        << 8 << "attribute 'offset' must be a finite number";
    QTest::newRow("garment far out")
        << QString::fromStdString(replaced(garment, garment + "    <garment id=\"shirt\" mesh=\"skin\" material=\"skin\" offset=\"0.2\"><box min=\"-1 1 -1\" max=\"1 1.4 1\"/></garment>\n"))
        << 8 << "at most 0.05";
    QTest::newRow("garment on an unknown mesh")
        << QString::fromStdString(replaced(garment, garment + "    <garment id=\"shirt\" mesh=\"hide\" material=\"skin\"><box min=\"-1 1 -1\" max=\"1 1.4 1\"/></garment>\n"))
        << 8 << "no mesh with id 'hide'";
    QTest::newRow("garment covering nothing")
        << QString::fromStdString(replaced(garment, garment + "    <garment id=\"shirt\" mesh=\"skin\" material=\"skin\"><box min=\"5 5 5\" max=\"6 6 6\"/></garment>\n"))
        << 8 << "covers no triangle";
    QTest::newRow("unsupported version")
        << QString::fromStdString(replaced("version=\"1\"", "version=\"7\"")) << 2 << "version 7 is not supported";
  }

  void errorsNameFileLineAndProblem() {
    QFETCH(QString, text);
    QFETCH(int, line);
    QFETCH(QString, expected);
    auto w = write(text.toStdString());
    auto avatar = test::loadAvatarFile(w->file.string());
    QVERIFY(!avatar.ok());
    const std::string& message = avatar.error().message;
    // "file:line: ..." or, for malformed XML, "file:line:column: ...".
    const std::string where = w->file.string() + ":" + std::to_string(line) + ":";
    QVERIFY2(message.rfind(where, 0) == 0, ("expected to start with " + where + ", got: " + message).c_str());
    QVERIFY2(message.find(expected.toStdString()) != std::string::npos, message.c_str());
    QVERIFY2(message.find('\n') == std::string::npos, "an error is one line");
  }

  void missingDescription() {
    auto avatar = test::loadAvatarFile("/nonexistent/avatar.xml");
    QVERIFY(!avatar.ok());
    QVERIFY(avatar.error().message.rfind("/nonexistent/avatar.xml: does not exist", 0) == 0);
  }
};

QTEST_APPLESS_MAIN(TestAvatarDescription)
#include "test_avatar_description.moc"
