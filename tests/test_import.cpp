// Importing through assimp: the MakeHuman mesh comes back on its real vertices, polygons are
// triangulated, normals face outward, and broken files are errors, not crashes.
#include <QtTest>

#include <fstream>
#include <set>
#include <tuple>

#include <glm/geometric.hpp>

#include "test_support.h"

namespace fs = std::filesystem;
using namespace avatara;
using avatara::test::dataFile;

namespace {

const io::ImportedMesh* object(const io::ImportedScene& scene, const std::string& name) {
  for (const auto& m : scene.meshes)
    if (m.mesh.name == name) return &m;
  return nullptr;
}

}  // namespace

class TestImport : public QObject {
  Q_OBJECT
 private slots:
  void makeHumanOnItsRealVertices() {
    const plugins::AssimpImporter importer;
    auto scene = importer.read(dataFile("Collada/human.zae"));
    QVERIFY2(scene.ok(), scene.ok() ? "" : scene.error().message.c_str());
    const io::ImportedMesh* body = object(*scene, "human-base");
    const io::ImportedMesh* eyes = object(*scene, "human-highpolyeyes");
    QVERIFY(body && eyes);
    // The file's counts: 13,380 positions in 13,378 quads; the eyes 1,064 in 1,020.
    QCOMPARE(body->mesh.vertexCount(), std::size_t(13380));
    QCOMPARE(body->mesh.sourceFaceCount, std::size_t(13378));
    QCOMPARE(body->mesh.triangleCount(), std::size_t(2 * 13378));
    QCOMPARE(eyes->mesh.vertexCount(), std::size_t(1064));
    QVERIFY(body->mesh.hasUvs());
    QCOMPARE(body->material, std::string("DefaultSkin"));
    QCOMPARE(eyes->material, std::string("Eye_brown"));
    QVERIFY(geometry::validate(body->mesh).empty());

    // In the file's own vertex order: the first and last positions of human-base-Position-array
    // and the first of the eyes' (as written in human.dae).
    // (assimp's float parser may differ from a correctly rounded one in the last bit.)
    QVERIFY(glm::length(body->mesh.positions.front() - glm::vec3(-0.0330f, 1.5565f, 0.1345f)) < 1e-6f);
    QVERIFY(glm::length(body->mesh.positions.back() - glm::vec3(0.0405f, 1.5515f, 0.1276f)) < 1e-6f);
    QVERIFY(glm::length(eyes->mesh.positions.front() - glm::vec3(0.0256f, 1.5532f, 0.1336f)) < 1e-6f);

    // Welded: no two vertices share a position.
    std::set<std::tuple<float, float, float>> unique;
    for (const auto& p : body->mesh.positions) unique.insert({p.x, p.y, p.z});
    QCOMPARE(unique.size(), body->mesh.vertexCount());

    // Every vertex is on some triangle, and normals are unit length.
    std::vector<bool> used(body->mesh.vertexCount(), false);
    for (const auto& t : body->mesh.triangles)
      for (auto v : t) used[v] = true;
    QVERIFY(std::all_of(used.begin(), used.end(), [](bool b) { return b; }));
    for (const auto& n : body->mesh.normals) QVERIFY(std::abs(glm::length(n) - 1.0f) < 1e-4f);

    // Normals face outward: at the tip of the nose toward +z, on the crown upward.
    std::size_t nose = 0, crown = 0;
    for (std::size_t i = 0; i < body->mesh.vertexCount(); ++i) {
      const auto& p = body->mesh.positions[i];
      if (std::abs(p.x) < 0.01f && p.z > body->mesh.positions[nose].z && p.y > 1.45f) nose = i;
      if (p.y > body->mesh.positions[crown].y) crown = i;
    }
    QVERIFY(body->mesh.normals[nose].z > 0.7f);
    QVERIFY(body->mesh.normals[crown].y > 0.7f);
  }

  void embeddedEyeTextureIsCarried() {
    const plugins::AssimpImporter importer;
    auto scene = importer.read(dataFile("Collada/human.zae"));
    QVERIFY(scene.ok());
    const model::Material* eye = nullptr;
    for (const auto& m : scene->materials)
      if (m.id == "Eye_brown") eye = &m;
    QVERIFY(eye);
    QVERIFY(eye->diffuseMap.name.find("brown_eye.png") != std::string::npos);
    QVERIFY(eye->diffuseMap.encoded.size() > 1000);
    QCOMPARE(eye->diffuseMap.encoded[1], std::uint8_t('P'));  // \x89PNG
  }

  void objQuadsWithUvSeamsWeldAndTriangulate() {
    // A cube of 6 quads whose faces each have their own texture coordinates: 24 corners with
    // distinct (position, uv) pairs, 8 real vertices.
    QTemporaryDir dir;
    const fs::path file = fs::path(dir.path().toStdString()) / "cube.obj";
    std::ofstream out(file);
    for (int v = 0; v < 8; ++v) out << "v " << (v & 1) << ' ' << ((v >> 1) & 1) << ' ' << ((v >> 2) & 1) << "\n";
    out << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    const int faces[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
    for (const auto& f : faces) out << "f " << f[0] << "/1 " << f[1] << "/2 " << f[2] << "/3 " << f[3] << "/4\n";
    out.close();

    const plugins::AssimpImporter importer;
    auto scene = importer.read(file);
    QVERIFY2(scene.ok(), scene.ok() ? "" : scene.error().message.c_str());
    QCOMPARE(scene->meshes.size(), std::size_t(1));
    const geometry::Mesh& mesh = scene->meshes[0].mesh;
    QCOMPARE(mesh.vertexCount(), std::size_t(8));
    QCOMPARE(mesh.triangleCount(), std::size_t(12));
    QCOMPARE(mesh.sourceFaceCount, std::size_t(6));
    QVERIFY(mesh.hasUvs());
    // The vertices come in the order of the file's "v" lines.
    for (int v = 0; v < 8; ++v) QCOMPARE(mesh.positions[v], glm::vec3(float(v & 1), float((v >> 1) & 1), float((v >> 2) & 1)));
    // Corner normals of a cube vertex average three faces: each points away from the centre.
    for (std::size_t i = 0; i < 8; ++i)
      QVERIFY(glm::dot(mesh.normals[i], mesh.positions[i] - glm::vec3(0.5f)) > 0.0f);
  }

  void gltfFromTheTestModels() {
    const plugins::AssimpImporter importer;
    auto scene = importer.read(dataFile("glTF/BoxTextured-glTF/BoxTextured.gltf"));
    QVERIFY2(scene.ok(), scene.ok() ? "" : scene.error().message.c_str());
    QCOMPARE(scene->meshes.size(), std::size_t(1));
    QCOMPARE(scene->meshes[0].mesh.vertexCount(), std::size_t(8));  // 24 split corners in the file
    QCOMPARE(scene->meshes[0].mesh.triangleCount(), std::size_t(12));
  }

  void brokenFilesAreErrors_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("name");
    QTest::newRow("garbage dae") << QByteArray("<COLLADA><library_geometries><geometry><mesh><source>")
                                 << "broken.dae";
    QTest::newRow("empty obj") << QByteArray("") << "empty.obj";
    QTest::newRow("binary noise") << QByteArray(4096, '\x07') << "noise.fbx";
    QTest::newRow("truncated zae") << QByteArray() << "truncated.zae";
  }

  void brokenFilesAreErrors() {
    QFETCH(QByteArray, content);
    QFETCH(QString, name);
    QTemporaryDir dir;
    const fs::path file = fs::path(dir.path().toStdString()) / name.toStdString();
    if (name == "truncated.zae") {
      std::ifstream in(dataFile("Collada/human.zae"), std::ios::binary);
      content.resize(20000);
      in.read(content.data(), content.size());
    }
    std::ofstream(file, std::ios::binary).write(content.constData(), content.size());
    const plugins::AssimpImporter importer;
    auto scene = importer.read(file);
    QVERIFY(!scene.ok());
    QVERIFY2(scene.error().message.find(file.string()) == 0, scene.error().message.c_str());
  }

  void missingFile() {
    const plugins::AssimpImporter importer;
    auto scene = importer.read("/nonexistent/human.zae");
    QVERIFY(!scene.ok());
    QVERIFY(scene.error().message.find("/nonexistent/human.zae") != std::string::npos);
  }

  void gltfWithIncorrectVertexArrays() {
    // assimp-testmodels ships this glTF as a known-bad file; we must not crash on it, and if
    // assimp reads it, every triangle must still refer to real vertices.
    const plugins::AssimpImporter importer;
    auto scene = importer.read(dataFile("glTF/IncorrectVertexArrays/Cube_v1.gltf"));
    if (scene.ok())
      for (const auto& m : scene->meshes) QVERIFY(geometry::validate(m.mesh).empty());
  }
};

QTEST_APPLESS_MAIN(TestImport)
#include "test_import.moc"
