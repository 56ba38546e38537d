// Levels of detail as a viewer and an animator would judge them: each level has the triangles it
// promises and none turned over; the lips' and lids' edges and the texture's seams are where
// they were; a smile moves the mouth corners on every level as on the full mesh; every vertex
// keeps skin weights that sum to one; painted regions and landmarks carry over; and the level
// chosen by size on screen does not flicker at a threshold.
#include <QtTest>

#include <map>

#include <glm/geometric.hpp>

#include "face_support.h"
#include "plugins/openmesh/levels_of_detail.h"
#include "runtime/body/rig.h"
#include "runtime/face/face_metrics.h"
#include "runtime/face/face_model.h"
#include "runtime/geometry/triangle_bvh.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/model/level_of_detail.h"
#include "test_support.h"

using namespace avatara;

namespace {

const geometry::Mesh& meshOf(const model::Avatar& avatar, const std::string& id) { return avatar.findMesh(id)->mesh; }

glm::vec3 faceNormal(const geometry::Mesh& mesh, const geometry::Triangle& t) {
  return glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
}

// The edges on one triangle only, as sorted vertex pairs.
std::vector<std::pair<glm::vec3, glm::vec3>> boundaryEdges(const geometry::Mesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) ++uses[std::minmax(t[c], t[(c + 1) % 3])];
  std::vector<std::pair<glm::vec3, glm::vec3>> edges;
  for (const auto& [edge, count] : uses)
    if (count == 1) edges.emplace_back(mesh.positions[edge.first], mesh.positions[edge.second]);
  return edges;
}

float length(const std::vector<std::pair<glm::vec3, glm::vec3>>& edges) {
  float sum = 0.0f;
  for (const auto& [a, b] : edges) sum += glm::distance(a, b);
  return sum;
}

}  // namespace

class TestLevelsOfDetail : public QObject {
  Q_OBJECT

  model::Avatar full_;
  std::vector<model::Avatar> levels_;

 private slots:
  void initTestCase() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    full_ = std::move(avatar).value();
    auto levels = plugins::makeLevels(full_);
    QVERIFY2(levels.ok(), levels.ok() ? "" : levels.error().message.c_str());
    levels_ = std::move(levels).value();
    QCOMPARE(levels_.size(), model::kLevelShares.size());
  }

  void eachLevelHasTheTrianglesItPromises() {
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      const float share = model::kLevelShares[l];
      for (const char* id : {"skin", "shirt", "trousers", "eyes", "teeth_upper", "teeth_lower", "hair"}) {
        const double expected = share * double(meshOf(full_, id).triangleCount());
        const double got = double(meshOf(levels_[l], id).triangleCount());
        qInfo("level %zu (%.0f%%) %s: %.0f triangles of %zu", l, share * 100.0, id, got, meshOf(full_, id).triangleCount());
        // At most its share (a small mesh may stop a little above, where what is left is its
        // hems and seams, which are kept); fewer where a garment hides the rest.
        const double slack = std::string(id) == "skin" ? 0.0 : std::max(40.0, 0.25 * expected);
        QVERIFY2(got <= 1.03 * expected + 2.0 + slack, id);
        QVERIFY2(got >= (l == 0 ? expected : 0.5 * expected), id);
      }
      // The skin under the clothes is not drawn on a coarser level; what shows gets the share.
      if (l > 0) QVERIFY(meshOf(levels_[l], "skin").triangleCount() >= std::size_t(0.9 * share * double(meshOf(full_, "skin").triangleCount())));
      // Small meshes and the scarf (in one piece) are kept as they are.
      for (const char* id : {"tongue", "scarf"})
        QCOMPARE(meshOf(levels_[l], id).triangleCount(), meshOf(full_, id).triangleCount());
      // The hair keeps its share of the strands, every one whole, its particles, springs and
      // partition with them, and a player's simulation still hangs each vertex on a particle.
      const model::DynamicMesh& hair = levels_[l].findPart("hair")->motion.dynamics.front();
      const geometry::Mesh& strands = meshOf(levels_[l], "hair");
      QCOMPARE(strands.triangleCount(), std::size_t(std::lround(share * 1200.0f)) * 10);  // 5 segments, 2 triangles each
      QCOMPARE(hair.particles.size(), std::size_t(std::lround(share * 1200.0f)) * 6);
      QCOMPARE(hair.particleOf.size(), strands.vertexCount());
      QCOMPARE(hair.isStatic.size(), hair.particles.size());
      QCOMPARE(hair.shapeOffsets.size(), hair.particles.size());
      for (const auto& spring : hair.springs) QVERIFY(spring.i < hair.particles.size() && spring.j < hair.particles.size());
      QCOMPARE(std::count(hair.isStatic.begin(), hair.isStatic.end(), true) * 1200,
               std::count(full_.findPart("hair")->motion.dynamics.front().isStatic.begin(),
                          full_.findPart("hair")->motion.dynamics.front().isStatic.end(), true) * std::lround(share * 1200.0f));
      QCOMPARE(geometry::validate(meshOf(levels_[l], "skin")), std::string());
    }
  }

  void noTriangleTurnsOver() {
    // The level's vertices are the full mesh's: each triangle must face the way the surface
    // faces at its corners (a flipped one shows its back), and none may be degenerate.
    // (A garment's hem, drawn in along its edges, has a few such triangles on the full mesh
    // already; a level may not add any.)
    for (const char* id : {"skin", "shirt", "trousers"}) {
      int onFull = -1;
      const geometry::Mesh& full = meshOf(full_, id);
      std::map<std::tuple<float, float, float>, glm::vec3> normalAt;
      for (std::size_t v = 0; v < full.vertexCount(); ++v)
        normalAt[{full.positions[v].x, full.positions[v].y, full.positions[v].z}] = full.normals[v];
      for (std::size_t l = 0; l < levels_.size(); ++l) {
        const geometry::Mesh& level = meshOf(levels_[l], id);
        int turned = 0, degenerate = 0;
        for (const auto& t : level.triangles) {
          const glm::vec3 n = faceNormal(level, t);
          if (glm::length(n) < 1e-12f) ++degenerate;
          glm::vec3 corners(0.0f);
          for (std::uint32_t v : t) corners += normalAt.at({level.positions[v].x, level.positions[v].y, level.positions[v].z});
          if (glm::dot(n, corners) <= 0.0f) ++turned;
        }
        qInfo("%s level %zu: %d of %zu triangles turned over, %d degenerate", id, l, turned, level.triangleCount(), degenerate);
        QCOMPARE(degenerate, 0);
        if (l == 0) onFull = turned;
        QVERIFY(turned <= onFull);
      }
    }
  }

  void hemsAndSeamsStayWhereTheyWere() {
    // Nothing covers the shirt: its hems are the full shirt's, to the micrometre.
    const geometry::Mesh& shirt = meshOf(full_, "shirt");
    const float hems = length(boundaryEdges(shirt));
    QVERIFY(hems > 0.5f);
    for (std::size_t l = 1; l < levels_.size(); ++l) {
      QCOMPARE(boundaryEdges(meshOf(levels_[l], "shirt")).size(), boundaryEdges(shirt).size());
      QVERIFY(std::abs(length(boundaryEdges(meshOf(levels_[l], "shirt"))) - hems) < 1e-4f);
    }
    const geometry::Mesh& full = meshOf(full_, "skin");
    for (std::size_t l = 1; l < levels_.size(); ++l) {
      const geometry::Mesh& level = meshOf(levels_[l], "skin");
      // Every corner's texture coordinate is one its vertex had on the full mesh: the seams
      // are where they were and no triangle takes a coordinate from across one.
      QVERIFY(level.hasUvs());
      std::map<std::tuple<float, float, float>, std::vector<glm::vec2>> uvsAt;
      for (std::size_t t = 0; t < full.triangleCount(); ++t)
        for (int c = 0; c < 3; ++c) {
          const glm::vec3 p = full.positions[full.triangles[t][c]];
          uvsAt[{p.x, p.y, p.z}].push_back(full.cornerUvs[3 * t + c]);
        }
      int foreign = 0;
      for (std::size_t t = 0; t < level.triangleCount(); ++t)
        for (int c = 0; c < 3; ++c) {
          const glm::vec3 p = level.positions[level.triangles[t][c]];
          const auto& known = uvsAt[{p.x, p.y, p.z}];
          const glm::vec2 uv = level.cornerUvs[3 * t + c];
          if (std::none_of(known.begin(), known.end(), [&](const glm::vec2& k) { return glm::distance(k, uv) < 1e-5f; })) ++foreign;
        }
      QCOMPARE(foreign, 0);
    }
  }

  void aSmileMovesTheMouthCornersAsOnTheFullMesh() {
    auto fullFace = face::loadFaceModel(full_);
    QVERIFY2(fullFace.ok(), fullFace.ok() ? "" : fullFace.error().message.c_str());
    const face::ActionUnitWeights smile = {{6, 1.0f}, {12, 1.0f}};
    const face::ActionUnitWeights open = {{26, 1.0f}, {25, 1.0f}};
    const test::Posed reference = test::pose(full_, *fullFace, smile);
    QVERIFY(reference.measured.mouthCornerLeft->y > 0.002f);
    const std::size_t skin = *full_.meshIndex("skin");
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      auto face = face::loadFaceModel(levels_[l]);
      QVERIFY2(face.ok(), face.ok() ? "" : face.error().message.c_str());
      const test::Posed smiled = test::pose(levels_[l], *face, smile);
      const float left = glm::distance(*smiled.measured.mouthCornerLeft, *reference.measured.mouthCornerLeft);
      const float right = glm::distance(*smiled.measured.mouthCornerRight, *reference.measured.mouthCornerRight);
      const auto deviation = model::surfaceDeviation(meshOf(full_, "skin"), reference.frame.meshes[skin].positions,
                                                     meshOf(levels_[l], "skin"), smiled.frame.meshes[skin].positions,
                                                     full_.findRegion("head")->vertices);
      const test::Posed opened = test::pose(levels_[l], *face, open), openedFull = test::pose(full_, *fullFace, open);
      const auto openDeviation = model::surfaceDeviation(meshOf(full_, "skin"), openedFull.frame.meshes[skin].positions,
                                                         meshOf(levels_[l], "skin"), opened.frame.meshes[skin].positions,
                                                         full_.findRegion("head")->vertices);
      qInfo("level %zu: mouth corners %.3f / %.3f mm from the full mesh's; surface %.2f mm off at rest, smile %.2f mm, "
            "jaw open %.2f mm, lip gap %.2f mm (full %.2f)",
            l, left * 1e3, right * 1e3, deviation.rest * 1e3, deviation.motion * 1e3, openDeviation.motion * 1e3, *opened.measured.lipGap * 1e3,
            *openedFull.measured.lipGap * 1e3);
      QVERIFY(smiled.measured.mouthCornerLeft->y > 0.002f);
      QVERIFY(left < 0.001f && right < 0.001f);
      QVERIFY(std::abs(*opened.measured.lipGap - *openedFull.measured.lipGap) < 0.001f);
      // The lids' edges are kept: a blink closes them on every level as on the full mesh.
      const test::Posed blink = test::pose(levels_[l], *face, {{45, 1.0f}}), blinkFull = test::pose(full_, *fullFace, {{45, 1.0f}});
      QVERIFY(std::abs(*blink.measured.eyelidGapLeft - *blinkFull.measured.eyelidGapLeft) < 0.0005f);
      QVERIFY(std::abs(*blink.measured.eyelidGapRight - *blinkFull.measured.eyelidGapRight) < 0.0005f);
    }
  }

  void skinWeightsSumToOneOnEveryVertex() {
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      const body::Rig& rig = *levels_[l].rig();
      QCOMPARE(rig.weights.vertexCount, meshOf(levels_[l], "skin").vertexCount());
      auto check = [&](const body::SkinWeights& weights, std::size_t vertices) {
        QCOMPARE(weights.vertexCount, vertices);
        for (std::uint32_t v = 0; v < vertices; ++v) {
          float sum = 0.0f;
          for (const auto& influence : weights.of(v)) sum += influence.weight;
          QVERIFY(std::abs(sum - 1.0f) < 1e-5f);
        }
      };
      check(rig.weights, meshOf(levels_[l], "skin").vertexCount());
      for (const auto& shell : rig.shells) check(shell.weights, meshOf(levels_[l], shell.mesh).vertexCount());
    }
    // A kept vertex keeps its weights (the level's vertices are the full mesh's).
    const body::Rig& full = *full_.rig();
    const body::Rig& coarse = *levels_.back().rig();
    const geometry::Mesh& fullSkin = meshOf(full_, "skin");
    const geometry::Mesh& coarseSkin = meshOf(levels_.back(), "skin");
    for (std::uint32_t v = 0; v < coarseSkin.vertexCount(); v += 97) {
      std::uint32_t same = 0;
      for (std::uint32_t u = 0; u < fullSkin.vertexCount(); ++u)
        if (fullSkin.positions[u] == coarseSkin.positions[v]) same = u;
      const auto a = full.weights.of(same), b = coarse.weights.of(v);
      QCOMPARE(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        QCOMPARE(a[k].joint, b[k].joint);
        QVERIFY(std::abs(a[k].weight - b[k].weight) < 1e-5f);
      }
    }
  }

  void regionsAndLandmarksCarryOver() {
    // A region painted by vertex on the full skin: the left half of the face, weight rising
    // toward the left, as the editor's brush would leave it.
    model::Avatar painted = full_;
    const geometry::Mesh& skin = meshOf(full_, "skin");
    model::RegionShape shape;
    shape.kind = model::RegionShape::Kind::Painted;
    shape.signature = geometry::meshSignature(skin);
    for (std::uint32_t v = 0; v < skin.vertexCount(); ++v) {
      const glm::vec3 p = skin.positions[v];
      if (p.y > 1.45f && p.x > 0.0f && p.z > 0.05f) {
        shape.vertices.push_back(v);
        shape.weights.push_back(std::min(1.0f, 0.2f + p.x * 10.0f));
      }
    }
    model::Region region;
    region.id = "brushed";
    region.mesh = "skin";
    region.definition.include.push_back({{shape}});
    region.vertices = shape.vertices;
    region.weights = shape.weights;
    painted.parts[0].geometry.regions.push_back(region);

    auto level = plugins::makeLevel(painted, 0.25f);
    QVERIFY2(level.ok(), level.ok() ? "" : level.error().message.c_str());
    const geometry::Mesh& coarse = meshOf(*level, "skin");
    const model::Region* carried = level->findRegion("brushed");
    QVERIFY(carried && !carried->vertices.empty());
    QCOMPARE(carried->definition.painted()->signature, geometry::meshSignature(coarse));
    for (std::size_t k = 0; k < carried->vertices.size(); ++k) {
      const glm::vec3 p = coarse.positions[carried->vertices[k]];
      QVERIFY(p.x > -0.002f && p.y > 1.44f);
      if (p.x > 0.004f && p.z > 0.06f) QVERIFY(std::abs(carried->weights[k] - std::min(1.0f, 0.2f + p.x * 10.0f)) < 1e-4f);
    }
    // Shape-defined regions are selected afresh: the lips are still painted, the head still whole.
    for (const char* id : {"lips", "mouth_interior", "head", "scalp"}) QVERIFY(!level->findRegion(id)->vertices.empty());
    // Landmarks stand where they stood, on vertices of the new mesh.
    for (const auto& part : full_.parts)
      for (const auto& landmark : part.geometry.landmarks) {
        const model::Landmark* moved = level->findLandmark(landmark.name);
        QVERIFY(moved);
        if (!landmark.vertex || landmark.mesh != "skin") continue;
        QCOMPARE(coarse.positions[*moved->vertex], skin.positions[*landmark.vertex]);
      }
  }

  void aMovingMeshIsRefused() {
    model::Avatar avatar = full_;
    auto replaced = model::replaceMeshGeometry(avatar, "hair", meshOf(full_, "hair"));
    QVERIFY(!replaced.ok());
    QVERIFY(replaced.error().message.find("mass-spring") != std::string::npos);
    QVERIFY(!model::replaceMeshGeometry(avatar, "nothing", {}).ok());
  }

  void theLevelBySizeOnScreenDoesNotFlicker() {
    model::LevelSelector selector;
    QCOMPARE(selector.select(3000.0f), std::size_t(0));
    QCOMPARE(selector.select(1000.0f), std::size_t(1));
    // Hovering around 800 px: it stays until clearly past the threshold either way.
    for (float h : {810.0f, 790.0f, 805.0f, 770.0f, 830.0f}) QCOMPARE(selector.select(h), std::size_t(1));
    QCOMPARE(selector.select(700.0f), std::size_t(2));
    for (float h : {790.0f, 820.0f, 860.0f}) QCOMPARE(selector.select(h), std::size_t(2));
    QCOMPARE(selector.select(900.0f), std::size_t(1));
    QCOMPARE(selector.select(10.0f), std::size_t(3));
    QCOMPARE(selector.select(5000.0f), std::size_t(0));
    QCOMPARE(model::LevelSelector().select(500.0f), std::size_t(2));
  }
};

QTEST_GUILESS_MAIN(TestLevelsOfDetail)
#include "test_levels_of_detail.moc"
