// The muscle face as a person sees it: a smile lifts and widens the mouth corners evenly, a
// frown brings the inner brows down and together, the jaw opens the lips by its angle, a blink
// closes the lids; Waters' falloff holds at the cone's edge and beyond Rf; and the same layout
// moves a subdivided or decimated copy of the face the same way.
#include <QtTest>

#include "runtime/core/angles.h"

#include <cstring>
#include <fstream>
#include <random>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "plugins/openmesh/mesh_topology.h"
#include "face_support.h"
#include "runtime/face/face_metrics.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "test_support.h"

using namespace avatara;
namespace fs = std::filesystem;

namespace {


using test::pose;
using test::Posed;

std::size_t nearestVertex(const geometry::Mesh& mesh, const glm::vec3& target) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < mesh.positions.size(); ++i)
    if (glm::length(mesh.positions[i] - target) < glm::length(mesh.positions[best] - target)) best = i;
  return best;
}

std::string writeTemp(const QTemporaryDir& dir, const std::string& name, const std::string& text) {
  const std::string path = (fs::path(dir.path().toStdString()) / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

class TestFace : public QObject {
  Q_OBJECT

  model::Avatar avatar_;
  face::FaceModel face_;
  std::size_t skin_ = 0;

 private slots:
  void initTestCase() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    avatar_ = std::move(avatar).value();
    auto face = face::loadFaceModel(avatar_);
    QVERIFY2(face.ok(), face.ok() ? "" : face.error().message.c_str());
    face_ = std::move(face).value();
    skin_ = face_.rig.faceMesh();
  }

  void theSampleLayoutHasThePapersMuscles() {
    int linear = 0, sphincters = 0, jaws = 0, lids = 0, lips = 0, tongues = 0;
    for (std::size_t i = 0; i < face_.rig.channelCount(); ++i) switch (face_.rig.channelKind(i)) {
        case face::ChannelKind::LinearMuscle: ++linear; break;
        case face::ChannelKind::Sphincter: ++sphincters; break;
        case face::ChannelKind::Jaw: ++jaws; break;
        case face::ChannelKind::Eyelid: ++lids; break;
        case face::ChannelKind::Lip: ++lips; break;
        case face::ChannelKind::Tongue: ++tongues; break;
      }
    QCOMPARE(linear, 26);  // 13 symmetric pairs
    QCOMPARE(sphincters, 1);
    QCOMPARE(jaws, 1);
    QCOMPARE(lids, 2);
    QCOMPARE(lips, 2);  // the upper lip's lift and the lower lip's tuck
    QCOMPARE(tongues, 1);
    QVERIFY(face_.knowledge.expressions.size() >= 60);
    QCOMPARE(face_.knowledge.visemes.size(), std::size_t(20));
    for (int au : {1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 16, 17, 18, 20, 22, 23, 24, 25, 26, 27, 43, 45})
      QVERIFY2(face_.knowledge.findActionUnit(au), qPrintable(QString("AU%1").arg(au)));
  }

  void mirroredMusclesMirrorTheLeft() {
    for (const auto& spec : face_.layout.linear) {
      if (spec.side != face::Side::Left) continue;
      const face::LinearMuscleSpec* right = nullptr;
      for (const auto& other : face_.layout.linear)
        if (other.muscle.name == spec.mirror) right = &other;
      QVERIFY2(right, spec.mirror.c_str());
      QCOMPARE(right->muscle.attachment, glm::vec3(-spec.muscle.attachment.x, spec.muscle.attachment.y, spec.muscle.attachment.z));
      QCOMPARE(right->muscle.zoneAngle, spec.muscle.zoneAngle);
    }
  }

  // The rig recomputes normals only around what it can move; every normal of every bent mesh
  // must be what a recompute of the whole mesh gives, to the bit, for any pose.
  void normalsAreThoseOfAWholeRecompute() {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int trial = 0; trial < 5; ++trial) {
      face::FacePose pose = face_.rig.neutral();
      for (std::size_t c = 0; c < pose.values.size(); ++c)
        if (trial > 0) pose.values[c] = face_.rig.rotator(c) ? unit(random) * face_.rig.rotator(c)->maxAngle : unit(random);
      model::AvatarFrame frame = model::restFrame(avatar_);
      face::evaluate(avatar_, face_.rig, pose, frame);
      QVERIFY(!face_.rig.meshes().empty());
      for (std::size_t mesh : face_.rig.meshes()) {
        std::vector<glm::vec3> whole;
        geometry::computeVertexNormals(frame.meshes[mesh].positions, frame.meshes[mesh].instance->mesh.triangles, whole);
        QCOMPARE(frame.meshes[mesh].normals.size(), whole.size());
        QVERIFY2(std::memcmp(whole.data(), frame.meshes[mesh].normals.data(), whole.size() * sizeof(glm::vec3)) == 0,
                 qPrintable(QString("mesh %1, pose %2").arg(mesh).arg(trial)));
      }
    }
  }

  void neutralIsTheIdentity() {
    model::AvatarFrame rest = model::restFrame(avatar_), frame = model::restFrame(avatar_);
    face::evaluate(avatar_, face_.rig, face_.rig.neutral(), frame);
    QCOMPARE(frame.meshes[skin_].positions, rest.meshes[skin_].positions);
  }

  void watersFalloff() {
    face::LinearMuscle m{"test", {0, 0, 0}, {0, 0, 1}, 30.0f * kPiF / 180.0f, 1.0f, 2.0f, 0.1f};
    // Strongest on the axis at Rs, pulled toward V1.
    const glm::vec3 d = m.displacement({0, 0, 1}, 1.0f);
    QVERIFY(std::abs(d.z + 0.1f) < 1e-6f && std::abs(d.x) < 1e-7f);
    // Half the contraction, half the displacement.
    QVERIFY(glm::length(m.displacement({0, 0, 1}, 0.5f) - 0.5f * d) < 1e-7f);
    // On the cone's edge and beyond it: nothing.
    const float omega = m.zoneAngle;
    QVERIFY(glm::length(m.displacement({std::sin(omega), 0, std::cos(omega)}, 1.0f)) < 1e-6f);
    QCOMPARE(m.displacement({std::sin(omega + 0.1f), 0, std::cos(omega + 0.1f)}, 1.0f), glm::vec3(0.0f));
    // Beyond Rf: nothing; between Rs and Rf: less than at Rs; at V1 itself: nothing.
    QCOMPARE(m.displacement({0, 0, 2.01f}, 1.0f), glm::vec3(0.0f));
    const float mid = glm::length(m.displacement({0, 0, 1.5f}, 1.0f));
    QVERIFY(mid > 0.0f && mid < 0.1f);
    QCOMPARE(m.displacement({0, 0, 0}, 1.0f), glm::vec3(0.0f));
    // The angular factor is cos(μ/Ω·π/2): at half the zone angle, cos(π/4) of the axis value.
    const float half = omega / 2.0f;
    const float atHalf = glm::length(m.displacement({std::sin(half), 0, std::cos(half)}, 1.0f));
    QVERIFY(std::abs(atHalf - 0.1f * std::cos(kPiF / 4.0f)) < 1e-5f);
  }

  void smileLiftsAndWidensTheMouthCornersEvenly() {
    const Posed p = pose(avatar_, face_, {{12, 1.0f}});
    const glm::vec3 left = *p.measured.mouthCornerLeft, right = *p.measured.mouthCornerRight;
    QVERIFY2(left.y > 0.003f, qPrintable(QString("left corner rose %1 m").arg(left.y)));
    QVERIFY(left.x > 0.002f && right.x < -0.002f);  // outward
    QVERIFY(std::abs(left.x + right.x) < 1e-5f && std::abs(left.y - right.y) < 1e-5f && std::abs(left.z - right.z) < 1e-5f);
    // The upper face moved, the brows did not.
    for (const auto& r : p.measured.regions)
      if (r.region.rfind("brow", 0) == 0) QCOMPARE(r.maxDisplacement, 0.0f);
  }

  void browLowererBringsTheInnerBrowsDownAndTogether() {
    const auto& rest = avatar_.findMesh("skin")->mesh;
    const Posed p = pose(avatar_, face_, {{4, 1.0f}});
    for (float side : {1.0f, -1.0f}) {
      const std::size_t v = nearestVertex(rest, {side * 0.016f, 1.578f, 0.142f});
      const glm::vec3 moved = p.frame.meshes[skin_].positions[v] - rest.positions[v];
      QVERIFY2(moved.y < -0.001f, qPrintable(QString("inner brow dy %1").arg(moved.y)));
      QVERIFY(side * moved.x < -0.0005f);  // toward the midline
    }
  }

  void jawOpensTheLipsByItsAngle() {
    const Posed p = pose(avatar_, face_, {{26, 1.0f}});
    const float angle = 13.0f * kPiF / 180.0f;  // AU26 in action_units.xml
    // The lower lip's centre turns about the jaw's pivot: the gap grows by its drop.
    const glm::vec3 lower = avatar_.findLandmark("lower_lip_center")->position;
    const auto jaw = std::find_if(face_.layout.rotators.begin(), face_.layout.rotators.end(),
                                  [](const face::RotatorSpec& r) { return r.rotator.kind == face::RotatorKind::Jaw; });
    QVERIFY(jaw != face_.layout.rotators.end());
    const glm::vec3 pivot = jaw->rotator.pivot;
    const float expected = lower.y - face::rotateAboutX(lower, pivot, angle).y;
    const float opened = *p.measured.lipGap - *p.measured.restLipGap;
    QVERIFY2(std::abs(opened - expected) < 0.15f * expected,
             qPrintable(QString("lip gap grew %1 m, expected %2 m").arg(opened).arg(expected)));
    QVERIFY(expected > 0.01f);
  }

  // Each viseme's lips as speakers' are measured (docs/face-knowledge.md, "How the visemes were
  // tuned"): the midline opening beyond rest in millimetres, the width between the corners
  // relative to rest, the lips' forward travel; f and v hold the lower lip at the upper incisors.
  void visemesArticulateAsSpeakersDo_data() {
    QTest::addColumn<int>("viseme");
    QTest::addColumn<double>("apertureMin");
    QTest::addColumn<double>("apertureMax");
    QTest::addColumn<double>("widthMin");  // relative to rest
    QTest::addColumn<double>("widthMax");
    QTest::addColumn<double>("protrusionMin");  // mm
    const double any = 9.0;
    QTest::newRow("1 b p m") << 1 << -3.0 << 0.3 << 0.8 << 1.05 << -any;
    QTest::newRow("2 f v") << 2 << 1.0 << 5.0 << 0.9 << 1.1 << -any;
    QTest::newRow("3 d t n") << 3 << 2.0 << 7.0 << 0.9 << 1.1 << -any;
    QTest::newRow("4 l") << 4 << 3.0 << 8.0 << 0.9 << 1.1 << -any;
    QTest::newRow("5 g k h") << 5 << 3.0 << 8.0 << 0.9 << 1.1 << -any;
    QTest::newRow("6 j q x th") << 6 << 2.0 << 7.0 << 0.95 << 1.15 << -any;
    QTest::newRow("7 zh ch sh r") << 7 << 3.0 << 8.0 << 0.75 << 0.95 << 1.0;
    QTest::newRow("8 z c s") << 8 << 1.5 << 5.0 << 1.0 << 1.15 << -any;
    QTest::newRow("9 a") << 9 << 10.0 << 15.0 << 0.95 << 1.1 << -any;
    QTest::newRow("10 ai") << 10 << 8.0 << 13.0 << 1.0 << 1.15 << -any;
    QTest::newRow("11 ao") << 11 << 9.0 << 14.0 << 0.85 << 0.98 << -any;
    QTest::newRow("12 o") << 12 << 7.0 << 12.0 << 0.7 << 0.9 << 2.0;
    QTest::newRow("13 ou") << 13 << 5.0 << 10.0 << 0.7 << 0.85 << 2.0;
    QTest::newRow("14 e") << 14 << 6.0 << 11.0 << 1.0 << 1.12 << -any;
    QTest::newRow("15 ei") << 15 << 5.0 << 10.0 << 1.0 << 1.12 << -any;
    QTest::newRow("16 er") << 16 << 3.0 << 8.0 << 0.85 << 0.98 << -any;
    QTest::newRow("17 i") << 17 << 3.0 << 8.0 << 1.12 << 1.3 << -any;
    QTest::newRow("18 u") << 18 << 2.0 << 6.0 << 0.65 << 0.8 << 3.0;
    QTest::newRow("19 ü") << 19 << 2.0 << 6.0 << 0.7 << 0.88 << 2.0;
  }

  void visemesArticulateAsSpeakersDo() {
    QFETCH(int, viseme);
    QFETCH(double, apertureMin);
    QFETCH(double, apertureMax);
    QFETCH(double, widthMin);
    QFETCH(double, widthMax);
    QFETCH(double, protrusionMin);
    face::FaceBlend blend(face_.rig, face_.bound);
    blend.addViseme(*face_.bound.viseme(viseme));
    model::AvatarFrame rest = model::restFrame(avatar_), frame = model::restFrame(avatar_);
    face::evaluate(avatar_, face_.rig, blend.pose(), frame);
    const auto m = face::measure(avatar_, face_, rest, frame);
    QVERIFY(m.lipGap && m.lipWidth && m.lipProtrusion && m.incisorToLowerLip);
    const double aperture = 1e3 * (*m.lipGap - *m.restLipGap), width = *m.lipWidth / *m.restLipWidth;
    const double protrusion = 1e3 * *m.lipProtrusion;
    const QString got = QString("aperture %1 mm, width %2 of rest, protrusion %3 mm, lower lip %4 mm from the incisors")
                            .arg(aperture, 0, 'f', 1).arg(width, 0, 'f', 2).arg(protrusion, 0, 'f', 1).arg(1e3 * *m.incisorToLowerLip, 0, 'f', 1);
    QVERIFY2(aperture >= apertureMin && aperture <= apertureMax, qPrintable(got));
    QVERIFY2(width >= widthMin && width <= widthMax, qPrintable(got));
    QVERIFY2(protrusion >= protrusionMin, qPrintable(got));
    if (viseme == 2) QVERIFY2(*m.incisorToLowerLip <= 0.002f, qPrintable(got));
    else QVERIFY2(*m.incisorToLowerLip > 0.002f || viseme == 1, qPrintable(got));  // only f and v bite the lip
  }

  // For l, d, t and n the tongue's tip rises to the ridge behind the upper teeth (against the
  // same viseme with the tongue left at rest), staying behind the upper incisors and inside the
  // lips; for an open vowel it lies low, as it does in speech.
  void theTongueTipRisesForAlveolars_data() {
    QTest::addColumn<int>("viseme");
    QTest::addColumn<double>("riseMin");  // mm
    QTest::addColumn<double>("riseMax");
    QTest::newRow("3 d t n") << 3 << 4.0 << 12.0;
    QTest::newRow("4 l") << 4 << 5.0 << 12.0;
    QTest::newRow("9 a") << 9 << 0.0 << 0.0;
  }
  void theTongueTipRisesForAlveolars() {
    QFETCH(int, viseme);
    QFETCH(double, riseMin);
    QFETCH(double, riseMax);
    const std::size_t tongue = *avatar_.meshIndex("tongue"), teeth = *avatar_.meshIndex("teeth_upper");
    const std::size_t tip = *face_.rig.channel("tongue_tip");
    face::FaceBlend blend(face_.rig, face_.bound);
    blend.addViseme(*face_.bound.viseme(viseme));
    face::FacePose spoken = blend.pose(), lying = spoken;
    lying.values[tip] = 0.0f;
    const auto top = [&](const face::FacePose& pose, std::size_t mesh, int axis) {
      model::AvatarFrame frame = model::restFrame(avatar_);
      face::evaluate(avatar_, face_.rig, pose, frame);
      float most = -1e9f;
      for (const glm::vec3& p : frame.meshes[mesh].positions) most = std::max(most, p[axis]);
      return most;
    };
    const double rise = 1e3 * (top(spoken, tongue, 1) - top(lying, tongue, 1));
    qInfo("viseme %d: the tongue rose %.1f mm", viseme, rise);
    QVERIFY2(rise >= riseMin - 1e-3 && rise <= riseMax + 1e-3, qPrintable(QString("the tongue rose %1 mm").arg(rise)));
    QVERIFY2(top(spoken, tongue, 2) <= top(spoken, teeth, 2), "the tongue came out in front of the upper teeth");
  }

  // The jaw turns the lower teeth whole: their normals are turned with them, not recomputed,
  // and come out as a recomputation would give them.
  void rigidlyTurnedMeshesKeepTrueNormals() {
    const Posed p = pose(avatar_, face_, {{26, 1.0f}});
    const std::size_t teeth = *avatar_.meshIndex("teeth_lower");
    QVERIFY(std::find(face_.rig.meshes().begin(), face_.rig.meshes().end(), teeth) == face_.rig.meshes().end());
    std::vector<glm::vec3> recomputed;
    geometry::computeVertexNormals(p.frame.meshes[teeth].positions, avatar_.meshAt(teeth)->mesh.triangles, recomputed);
    float worst = 0.0f;
    for (std::size_t v = 0; v < recomputed.size(); ++v)
      worst = std::max(worst, glm::distance(recomputed[v], p.frame.meshes[teeth].normals[v]));
    QVERIFY2(worst < 1e-3f, qPrintable(QString("a normal is %1 off").arg(worst)));
    QVERIFY(p.frame.meshes[teeth].normals != p.rest.meshes[teeth].normals);  // they did turn
  }

  void blinkClosesTheEyelids() {
    const Posed p = pose(avatar_, face_, {{45, 1.0f}});
    QVERIFY(*p.measured.restEyelidGapLeft > 0.005f);
    QVERIFY2(*p.measured.eyelidGapLeft < 0.15f * *p.measured.restEyelidGapLeft,
             qPrintable(QString("left lid gap %1 of %2").arg(*p.measured.eyelidGapLeft).arg(*p.measured.restEyelidGapLeft)));
    QVERIFY(std::abs(*p.measured.eyelidGapLeft - *p.measured.eyelidGapRight) < 1e-4f);
    // The lower lid and the mouth did not move.
    QCOMPARE(p.frame.meshes[skin_].positions[*avatar_.findLandmark("lower_lid_left")->vertex],
             p.rest.meshes[skin_].positions[*avatar_.findLandmark("lower_lid_left")->vertex]);
    QCOMPARE(*p.measured.lipGap, *p.measured.restLipGap);
  }

  void speechOnASmilingFace() {
    // Joy and the open viseme "a" at once: the corners stay up while the jaw opens.
    face::FaceBlend blend(face_.rig, face_.bound);
    blend.addExpression(*face_.bound.expression("joy"));
    blend.addViseme(*face_.bound.viseme(9));
    model::AvatarFrame rest = model::restFrame(avatar_), frame = model::restFrame(avatar_);
    face::evaluate(avatar_, face_.rig, blend.pose(), frame);
    const auto m = face::measure(avatar_, face_, rest, frame);
    const Posed viseme = pose(avatar_, face_, face_.knowledge.findViseme(9)->actionUnits);
    QVERIFY(*m.lipGap - *m.restLipGap > 0.01f);
    QVERIFY(m.mouthCornerLeft->x > viseme.measured.mouthCornerLeft->x + 0.002f);  // wider than speech alone
  }

  void sameLayoutOnAnotherTopology_data() {
    QTest::addColumn<QString>("change");
    QTest::newRow("subdivided") << "subdivide";
    QTest::newRow("decimated") << "decimate";
  }

  void sameLayoutOnAnotherTopology() {
    QFETCH(QString, change);
    const geometry::Mesh& original = avatar_.findMesh("skin")->mesh;
    auto changed = change == "subdivide" ? plugins::subdivide(original, 1) : plugins::decimate(original, 0.6f);
    QVERIFY2(changed.ok(), changed.ok() ? "" : changed.error().message.c_str());
    QVERIFY(changed->vertexCount() != original.vertexCount());

    model::Avatar other = avatar_;
    for (auto& part : other.parts)
      for (auto& mesh : part.geometry.meshes)
        if (mesh.id == "skin") mesh.mesh = *changed;
    auto rig = face::FaceRig::bind(face_.layout, other);
    QVERIFY2(rig.ok(), rig.ok() ? "" : rig.error().message.c_str());

    const face::ActionUnitWeights smileAndOpen = {{12, 1.0f}, {26, 1.0f}, {4, 1.0f}, {45, 1.0f}};
    auto bound = face::BoundKnowledge::bind(face_.knowledge, *rig);
    QVERIFY2(bound.ok(), bound.ok() ? "" : bound.error().message.c_str());
    face::FaceBlend a(face_.rig, face_.bound), b(*rig, *bound);
    a.addActionUnits(smileAndOpen);
    b.addActionUnits(smileAndOpen);
    model::AvatarFrame fa = model::restFrame(avatar_), fb = model::restFrame(other);
    face::evaluate(avatar_, face_.rig, a.pose(), fa);
    face::evaluate(other, *rig, b.pose(), fb);

    // Compare the displacement at every vertex the two meshes share.
    std::unordered_map<std::string, std::size_t> byPosition;
    auto key = [](const glm::vec3& p) { return std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z); };
    for (std::size_t i = 0; i < original.vertexCount(); ++i) byPosition[key(original.positions[i])] = i;
    std::vector<float> errors;
    float moved = 0.0f;
    for (std::size_t j = 0; j < changed->vertexCount(); ++j) {
      auto it = byPosition.find(key(changed->positions[j]));
      if (it == byPosition.end()) continue;
      const glm::vec3 da = fa.meshes[skin_].positions[it->second] - original.positions[it->second];
      const glm::vec3 db = fb.meshes[skin_].positions[j] - changed->positions[j];
      errors.push_back(glm::length(da - db));
      moved = std::max(moved, glm::length(da));
    }
    QVERIFY(errors.size() > original.vertexCount() / 2);
    std::sort(errors.begin(), errors.end());
    const float p99 = errors[errors.size() * 99 / 100];
    double sum = 0.0;
    for (float e : errors) sum += double(e) * e;
    const double rms = std::sqrt(sum / double(errors.size()));
    qInfo("%s: %zu shared vertices, largest motion %.2f mm, error rms %.4f mm, p99 %.3f mm, max %.3f mm",
          qPrintable(change), errors.size(), moved * 1e3, rms * 1e3, p99 * 1e3, errors.back() * 1e3);
    QVERIFY(moved > 0.01f);
    QVERIFY(rms < 0.0002);
    QVERIFY(p99 < 0.001f);
  }

  void badLayoutsAreRejected_data() {
    QTest::addColumn<QString>("muscle");
    QTest::addColumn<QString>("expected");
    const QString ok = R"(attachment="0 0 0" insertion="0 0 1" zone-angle="30" inner-radius="1" outer-radius="2" elasticity="0.1")";
    QTest::newRow("Rf < Rs") << QString(ok).replace(R"(outer-radius="2")", R"(outer-radius="0.5")")
                             << "attribute 'outer-radius' must exceed 'inner-radius'";
    QTest::newRow("NaN") << QString(ok).replace(R"(elasticity="0.1")", R"(elasticity="nan")")
                         << "attribute 'elasticity' must be a finite number up to 1e6 in size, got 'nan'";
    QTest::newRow("huge") << QString(ok).replace(R"(elasticity="0.1")", R"(elasticity="3e38")")
                          << "attribute 'elasticity' must be a finite number up to 1e6 in size, got '3e38'";
    QTest::newRow("K beyond the muscle") << QString(ok).replace(R"(elasticity="0.1")", R"(elasticity="3")")
                                         << "attribute 'elasticity' must be 0 to the outer radius";
    QTest::newRow("zone angle") << QString(ok).replace(R"(zone-angle="30")", R"(zone-angle="200")") << "zone-angle";
    QTest::newRow("unknown region") << ok + R"( region="nose")" << "no <region name=\"nose\">";
    QTest::newRow("misspelt attribute") << QString(ok).replace("elasticity", "elastic") << "unknown attribute 'elastic'";
  }

  void badLayoutsAreRejected() {
    QFETCH(QString, muscle);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const std::string file = writeTemp(dir, "muscles.xml",
                                       "<muscle-layout version=\"1\" mesh=\"skin\">\n\n  <linear name=\"m\" " +
                                           muscle.toStdString() + "/>\n</muscle-layout>\n");
    auto layout = face::loadMuscleLayout(file);
    QVERIFY(!layout.ok());
    const std::string& message = layout.error().message;
    QVERIFY2(message.rfind(file + ":3: ", 0) == 0, message.c_str());
    QVERIFY2(message.find(expected.toStdString()) != std::string::npos, message.c_str());
  }

  void unknownMuscleInAKnowledgeBaseIsRejected() {
    QTemporaryDir dir;
    const std::string units = writeTemp(dir, "units.xml",
                                        "<action-units version=\"1\">\n  <au id=\"12\" name=\"smile\">\n"
                                        "    <pair name=\"zygomatic_majr\" value=\"1\"/>\n  </au>\n</action-units>\n");
    auto knowledge = face::loadFaceKnowledge(units, face_.knowledge.expressionFile, face_.knowledge.visemeFile);
    QVERIFY(knowledge.ok());  // the files parse; the muscle is unknown only to this rig
    const auto status = face::checkAgainst(*knowledge, face_.rig);
    QVERIFY(!status.ok());
    QVERIFY2(status.error().message.rfind(units + ":3: unknown muscle or rotator 'zygomatic_majr_left'", 0) == 0,
             status.error().message.c_str());
  }
};

QTEST_APPLESS_MAIN(TestFace)
#include "test_face.moc"
