// BVH from every common exporter: a corpus we write at test time (fixtures/bvh_corpus.h) in the
// naming conventions, up axes, units and quirks of Mixamo, Unity, MakeHuman, Biovision, Rokoko,
// Perception Neuron and Unreal (and one with no names at all). Each plays on the avatar upright, facing the camera, with its left
// arm rising on the avatar's left arm and its step going forward; or is refused with a message
// that names what was found. The real CMU and Biovision captures still map by their names.
#include <QtTest>

#include <glm/gtc/quaternion.hpp>

#include "fixtures/bvh_corpus.h"
#include "fixtures/sample_files.h"
#include "runtime/body/bvh.h"
#include "runtime/body/skeleton_mapping.h"
#include "runtime/core/xml_file.h"
#include "test_support.h"

using namespace avatara;

class TestSkeletonMapping : public QObject {
  Q_OBJECT

  std::vector<body::JointMap> maps_;
  QTemporaryDir corpus_;
  std::string corpusFile(const std::string& name) const { return (std::filesystem::path(corpus_.path().toStdString()) / name).string(); }

  struct Pose {
    std::vector<glm::mat4> model;
    glm::vec3 at(const body::Skeleton& s, const char* joint) const { return glm::vec3(model[*s.find(joint)][3]); }
  };
  static Pose posed(const body::Skeleton& s, const body::Clip& clip, std::size_t frame) {
    Pose p;
    p.model.resize(s.size());
    body::localToModel(s, clip.frame(frame), p.model);
    return p;
  }

 private slots:
  void initTestCase() {
    auto maps = body::loadJointMaps(test::sampleJointMaps());
    QVERIFY(maps.ok());
    maps_ = std::move(maps).value();
    QVERIFY(corpus_.isValid() && test::writeBvhCorpus(corpus_.path().toStdString()));
  }

  void foldedNamesIgnoreCaseSeparatorsAndPrefixes() {
    QCOMPARE(body::foldedJointName("mixamorig:LeftUpLeg"), std::string("leftupleg"));
    QCOMPARE(body::foldedJointName("Left_Up-Leg"), std::string("leftupleg"));
    QCOMPARE(body::foldedJointName("Bip01 L Thigh"), std::string("lthigh"));
  }

  void everyConventionPlaysUprightFacingTheCamera() {
    const body::Skeleton& biped = test::sampleBiped();
    const body::Clip rest = [&] {
      body::Clip c;
      c.jointCount = biped.size();
      c.frameTime = 1.0f / 30.0f;
      c.poses = body::restPose(biped);
      return c;
    }();
    const Pose restPose = posed(biped, rest, 0);
    const float restHeight = restPose.at(biped, "head").y - restPose.at(biped, "pelvis").y;
    const float restAcross = restPose.at(biped, "thigh_left").x - restPose.at(biped, "thigh_right").x;
    auto expectations = XmlFile::load(test::sourcePath("tests/data/bvh/expected.xml"));
    QVERIFY(expectations.ok());
    std::size_t played = 0, refused = 0;
    for (pugi::xml_node e : expectations->root().children()) {
      if (e.type() != pugi::node_element) continue;
      const std::string name = e.attribute("name").value();
      auto motion = body::readBvh(corpusFile(name));
      QVERIFY2(motion.ok(), (name + ": " + (motion.ok() ? "" : motion.error().message)).c_str());
      auto capture = body::retargetCapture(motion->skeleton, motion->toClip(), biped, maps_);
      if (std::string_view(e.name()) == "refused") {
        QVERIFY2(!capture.ok(), (name + " should be refused").c_str());
        QVERIFY2(capture.error().message.find(e.attribute("text").value()) != std::string::npos, capture.error().message.c_str());
        QVERIFY(capture.error().message.find("convention") != std::string::npos);
        QVERIFY(capture.error().message.find("left over") != std::string::npos);
        ++refused;
        continue;
      }
      QVERIFY2(capture.ok(), (name + ": " + (capture.ok() ? "" : capture.error().message)).c_str());
      const body::SkeletonReading& r = capture->reading;
      const std::string what = name + " (read as " + r.convention + ", up " + r.upAxis + ", unit " + r.unit + ")";
      if (e.attribute("convention")) QVERIFY2(r.convention == e.attribute("convention").value(), what.c_str());
      QVERIFY2(r.upAxis == e.attribute("up").value(), what.c_str());
      QVERIFY2(r.unit == e.attribute("unit").value(), what.c_str());
      if (e.attribute("structure")) QVERIFY2(r.byStructure, what.c_str());
      QVERIFY(r.missing.empty());

      const body::Clip& clip = capture->retargeted.clip;
      const Pose first = posed(biped, clip, 0), last = posed(biped, clip, clip.frameCount() - 1);
      // Upright: the head above the hips by what it is at rest.
      const float height = first.at(biped, "head").y - first.at(biped, "pelvis").y;
      QVERIFY2(height > 0.9f * restHeight && height < 1.1f * restHeight, (what + ": head " + std::to_string(height) + " m above the hips").c_str());
      // Facing the camera: the left thigh on the side it is at rest.
      const float across = first.at(biped, "thigh_left").x - first.at(biped, "thigh_right").x;
      QVERIFY2(across * restAcross > 0 && std::abs(across) > 0.5f * std::abs(restAcross), (what + ": hips turned").c_str());
      // The arms as the capture holds them first: straight out to the sides (its T-pose), not
      // twisted down or forward by a rest pose that says nothing.
      for (const char* side : {"left", "right"}) {
        const glm::vec3 arm = glm::normalize(first.at(biped, (std::string("hand_") + side).c_str()) -
                                             first.at(biped, (std::string("upperarm_") + side).c_str()));
        const float outward = (std::string(side) == "left") == (restAcross > 0) ? arm.x : -arm.x;
        QVERIFY2(outward > 0.95f, (what + ": the " + side + " arm points " + std::to_string(arm.x) + " " + std::to_string(arm.y) + " " +
                                   std::to_string(arm.z)).c_str());
      }
      // The shoulders where the avatar's are: a clavicle turned by a rest pose that says nothing
      // lifts a shoulder to the ear.
      for (const char* side : {"left", "right"}) {
        const std::string upper = std::string("upperarm_") + side;
        const float lift = (first.at(biped, upper.c_str()) - first.at(biped, "neck")).y -
                           (restPose.at(biped, upper.c_str()) - restPose.at(biped, "neck")).y;
        QVERIFY2(std::abs(lift) < 0.03f, (what + ": the " + side + " shoulder is " + std::to_string(lift) + " m off its place").c_str());
      }
      // Its left arm rises, on the avatar's left; the right stays.
      const float leftRise = last.at(biped, "hand_left").y - first.at(biped, "hand_left").y;
      const float rightRise = last.at(biped, "hand_right").y - first.at(biped, "hand_right").y;
      QVERIFY2(leftRise > 0.3f && std::abs(rightRise) < 0.05f,
               (what + ": the left hand rises " + std::to_string(leftRise) + " m, the right " + std::to_string(rightRise)).c_str());
      // It steps forward (toward the camera, +z), by about the 0.29 m it stepped, scaled.
      const float step = last.at(biped, "pelvis").z - first.at(biped, "pelvis").z;
      QVERIFY2(step > 0.15f && step < 0.45f, (what + ": the hips travel " + std::to_string(step) + " m forward").c_str());
      QVERIFY(std::abs(last.at(biped, "pelvis").y - first.at(biped, "pelvis").y) < 0.02f);  // not up the frame
      ++played;
    }
    qInfo("%zu files played upright and facing the camera, %zu refused with the reason", played, refused);
  }

  void realCapturesKeepTheirConventions() {
    for (auto [file, convention] : {std::pair{"BVH/01_01.bvh", "cmu"}, std::pair{"BVH/Boxing_Toes.bvh", "biovision"}}) {
      auto motion = body::readBvh(test::dataFile(file));
      QVERIFY(motion.ok());
      auto r = body::readSkeleton(motion->skeleton, nullptr, maps_, test::sampleBiped());
      QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
      QCOMPARE(r->convention, std::string(convention));
      QVERIFY(!r->byStructure);
      QCOMPARE(r->upAxis, std::string("+y"));
    }
  }

  // The hierarchy alone finds the limbs the names say: for every file whose convention names
  // them, the structural reading (no joint maps at all) maps each limb's joints to the same
  // source joints.
  void theStructureAgreesWithTheNames() {
    std::vector<std::string> files = {test::dataFile("BVH/01_01.bvh").string(), test::dataFile("BVH/01_03.bvh").string(),
                                      test::dataFile("BVH/Boxing_Toes.bvh").string()};
    for (const char* f : {"mixamo_cm", "unity_zero_pose", "biovision_inches", "rokoko_zup", "neuron_fingers", "unreal_twist"})
      files.push_back(corpusFile(std::string(f) + ".bvh"));
    const std::vector<std::string> limbs = {"pelvis", "head", "upperarm_left", "forearm_left", "hand_left", "upperarm_right",
                                            "forearm_right", "hand_right", "thigh_left", "calf_left", "foot_left", "thigh_right",
                                            "calf_right", "foot_right", "clavicle_left", "clavicle_right"};
    for (const std::string& file : files) {
      auto motion = body::readBvh(file);
      QVERIFY(motion.ok());
      const body::Clip clip = motion->toClip();
      auto named = body::readSkeleton(motion->skeleton, &clip, maps_, test::sampleBiped());
      auto structural = body::readSkeleton(motion->skeleton, &clip, {}, test::sampleBiped());
      QVERIFY2(named.ok() && structural.ok(), file.c_str());
      QVERIFY2(structural->byStructure, file.c_str());
      auto sourceOf = [](const body::SkeletonReading& r, const std::string& target) {
        for (const auto& [from, to] : r.map.joints)
          if (to == target) return from;
        return std::string("(none)");
      };
      for (const std::string& limb : limbs)
        QVERIFY2(sourceOf(*named, limb) == sourceOf(*structural, limb),
                 qPrintable(QString("%1: %2 is %3 by name, %4 by structure")
                                .arg(QString::fromStdString(file), QString::fromStdString(limb),
                                     QString::fromStdString(sourceOf(*named, limb)), QString::fromStdString(sourceOf(*structural, limb)))));
    }
  }

  void theUpAxisCanBeGiven() {
    auto motion = body::readBvh(corpusFile("rokoko_zup.bvh"));
    QVERIFY(motion.ok());
    auto r = body::readSkeleton(motion->skeleton, nullptr, maps_, test::sampleBiped(), {glm::vec3(0, 1, 0), 0.01f});
    QVERIFY(r.ok());
    QCOMPARE(r->upAxis, std::string("+y"));  // as told, though the figure stands along z
    QVERIFY(r->upGiven);
    QCOMPARE(r->metresPerUnit, 0.01f);
  }
};

QTEST_APPLESS_MAIN(TestSkeletonMapping)
#include "test_skeleton_mapping.moc"
