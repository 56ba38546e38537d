// The body as a person sees it: the rest pose skins to the rest mesh, the thigh does not drag
// the hand, dual quaternions keep a twisted forearm's volume where linear blending collapses it,
// every SIMD path agrees, and a retargeted capture keeps the shape of its motion.
#include <QtTest>

#include <array>
#include <cstring>
#include <fstream>

#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "runtime/body/bvh.h"
#include "runtime/body/fold_relaxation.h"
#include "runtime/body/retarget.h"
#include "runtime/body/rig.h"
#include "runtime/body/shoulder_rhythm.h"
#include "runtime/body/shoulder_volume.h"
#include "runtime/core/angles.h"
#include "runtime/geometry/segment.h"
#include "runtime/body/skinning.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/body/keyframe_clip.h"
#include "runtime/player/avatar_evaluator.h"
#include "runtime/player/performance_metrics.h"
#include "fixtures/sample_files.h"
#include "test_support.h"

using namespace avatara;
using avatara::test::dataFile;
namespace fs = std::filesystem;

namespace {

std::vector<glm::mat4> modelOf(const body::Skeleton& skeleton, std::vector<body::JointPose> pose) {
  std::vector<glm::mat4> model(skeleton.size());
  body::localToModel(skeleton, pose, model);
  return model;
}

// A cylinder along +x from 0 to 2, radius 1, rings every 0.05; two joints at x=0 and x=1,
// weights blending linearly over 0.6 < x < 1.4: a forearm and its wrist.
struct Cylinder {
  std::vector<glm::vec3> positions, normals;
  body::SkinWeights weights;
  Cylinder() {
    std::vector<body::VertexInfluences> influences;
    for (int ring = 0; ring <= 40; ++ring) {
      const float x = 0.05f * float(ring);
      const float w = std::clamp((x - 0.6f) / 0.8f, 0.0f, 1.0f);
      for (int k = 0; k < 16; ++k) {
        const float a = 6.2831853f * float(k) / 16.0f;
        positions.emplace_back(x, std::cos(a), std::sin(a));
        normals.emplace_back(0.0f, std::cos(a), std::sin(a));
        influences.push_back({body::Influence{0, 1.0f - w}, body::Influence{1, w}});
      }
    }
    weights = body::SkinWeights::fromInfluences(influences);
  }
  // Mean distance from the axis of the ring at x = 1, after skinning.
  static float radiusAtMiddle(const std::vector<glm::vec3>& skinned) {
    float sum = 0.0f;
    for (int k = 0; k < 16; ++k) {
      const glm::vec3 p = skinned[std::size_t(20 * 16 + k)];
      sum += std::sqrt(p.y * p.y + p.z * p.z);
    }
    return sum / 16.0f;
  }
};

// A skin of random rigid joints (turned by up to 3 radians, so that their rotations often lie in
// opposite hemispheres) and random vertices with one to four influences, in runs of `run`
// vertices with the same count: vertex v's k-th on joint (vertexStep·v + influenceStep·k) mod
// joints, weighted firstWeight + k.
struct RandomSkin {
  std::vector<glm::mat4> matrices;
  std::vector<glm::vec3> positions, normals;
  body::SkinWeights weights;

  RandomSkin(unsigned seed, std::size_t joints, std::size_t vertices, std::size_t vertexStep, std::size_t influenceStep,
             float firstWeight, std::size_t run = 1) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    for (std::size_t j = 0; j < joints; ++j) {
      glm::mat4 m = glm::rotate(glm::mat4(1.0f), 3.0f * unit(random), glm::normalize(glm::vec3(unit(random), unit(random), 1.0f)));
      m[3] = glm::vec4(unit(random), unit(random), unit(random), 1.0f);
      matrices.push_back(m);
    }
    std::vector<body::VertexInfluences> influences;
    for (std::size_t v = 0; v < vertices; ++v) {
      positions.emplace_back(unit(random), unit(random), unit(random));
      normals.emplace_back(unit(random), unit(random), unit(random));
      body::VertexInfluences i{};
      for (std::size_t k = 0; k <= v / run % 4; ++k)
        i[k] = {std::uint16_t((vertexStep * v + influenceStep * k) % joints), firstWeight + float(k)};
      influences.push_back(i);
    }
    weights = body::SkinWeights::fromInfluences(influences);
  }

  bool skin(body::SkinningMethod method, body::SimdPath path, std::size_t threads, std::vector<glm::vec3>& p,
            std::vector<glm::vec3>& n) const {
    p.resize(positions.size());
    n.resize(positions.size());
    return body::SkinningJob{matrices, &weights, positions, normals, p, n}.run(method, path, threads);
  }
};

}  // namespace

class TestBody : public QObject {
  Q_OBJECT

  model::Avatar avatar_;
  const body::Rig* rig_ = nullptr;

  // The rig's joints in the standing pose and at the end of a second's gesture clip over it
  // whose one key holds `joints` (<joint> elements).
  std::array<std::vector<glm::mat4>, 2> standingAndKeyed(const std::string& joints) const {
    QTemporaryDir dir;
    const fs::path file = fs::path(dir.path().toStdString()) / "keyed.xml";
    std::ofstream(file) << "<gesture-clip version=\"1\" name=\"keyed\" function=\"keyed\" base=\""
                        << test::sourcePath("samples/motions/poses/standing.xml") << "\">\n  <key time=\"0\"/>\n  <key time=\"1\">"
                        << joints << "</key>\n</gesture-clip>\n";
    auto keyed = body::loadKeyframedClip(file, rig_->skeleton);
    if (!keyed.ok()) qFatal("%s", keyed.error().message.c_str());
    const auto worldAt = [&](std::size_t frame) {
      const auto sample = keyed->clip.frame(frame);
      std::vector<body::JointPose> pose(sample.begin(), sample.end());
      std::vector<glm::mat4> world(rig_->skeleton.size());
      body::poseBody(rig_->skeleton, rig_->shoulders, pose, world);
      return world;
    };
    return {worldAt(0), worldAt(keyed->clip.frameCount() - 1)};
  }

  // A capture of assimp-testmodels (`name`, e.g. "BVH/01_01.bvh") retargeted onto the rig by
  // the avatar's joint maps.
  Result<body::Clip> capture(const std::string& name) const {
    auto maps = body::loadJointMaps(avatar_.jointMaps());
    if (!maps.ok()) return maps.error();
    auto motion = body::readBvh(dataFile(name));
    if (!motion.ok()) return motion.error();
    const body::JointMap* map = body::chooseJointMap(*maps, motion->skeleton);
    if (!map) return Error{name + ": no joint map fits its skeleton"};
    auto retargeted = body::retarget(motion->skeleton, motion->toClip(), rig_->skeleton, *map);
    if (!retargeted.ok()) return retargeted.error();
    return std::move(retargeted->clip);
  }

 private slots:
  void initTestCase() {
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    avatar_ = std::move(avatar).value();
    rig_ = avatar_.rig();
    QVERIFY(rig_);
  }

  void theSmallBipedFixtureIsTheRigsSkeleton() {
    // Suites about motion use test::sampleBiped() instead of loading the meshes; it must be the
    // very skeleton the avatar's rig is fitted to.
    const body::Skeleton& small = test::sampleBiped();
    QCOMPARE(small.size(), rig_->skeleton.size());
    for (std::size_t j = 0; j < small.size(); ++j) {
      QCOMPARE(small.joints[j].name, rig_->skeleton.joints[j].name);
      QCOMPARE(small.joints[j].parent, rig_->skeleton.joints[j].parent);
      QVERIFY(glm::length(small.joints[j].offset - rig_->skeleton.joints[j].offset) < 1e-6f);
    }
  }

  void defaultJobIsInvalid() {
    const body::SkinningJob job;
    QVERIFY(!job.validate());
    QVERIFY(!job.run());
  }

  void markersAreAnatomical() {
    const auto& m = rig_->markers;
    for (const char* side : {"_left", "_right"}) {
      const std::string s = side;
      QVERIFY(m.at("ankle" + s).y < m.at("knee" + s).y && m.at("knee" + s).y < m.at("hip" + s).y);
      QVERIFY(m.at("hip" + s).y < m.at("shoulder" + s).y);
      QVERIFY(std::abs(m.at("wrist" + s).x) > std::abs(m.at("elbow" + s).x));
      QVERIFY(std::abs(m.at("elbow" + s).x) > std::abs(m.at("shoulder" + s).x));
    }
    QVERIFY(m.at("pelvis").y < m.at("chest").y && m.at("chest").y < m.at("neck").y && m.at("neck").y < m.at("head").y);
    // Left and right mirror each other on a symmetric mesh.
    QVERIFY(std::abs(m.at("knee_left").x + m.at("knee_right").x) < 1e-3f);
    QVERIFY(std::abs(m.at("wrist_left").y - m.at("wrist_right").y) < 1e-3f);
    // The skeleton is a biped with hands and fingers.
    QVERIFY(rig_->skeleton.find("index_03_left") && rig_->skeleton.find("toes_right") && rig_->skeleton.find("head"));
  }

  void weightsAreNormalisedWithAtMostFour() {
    const std::size_t n = avatar_.findMesh(rig_->mesh)->mesh.vertexCount();
    QCOMPARE(rig_->weights.vertexCount, n);
    std::size_t total = 0;
    for (std::uint32_t v = 0; v < n; ++v) {
      const auto influences = rig_->weights.of(v);
      QVERIFY(!influences.empty() && influences.size() <= 4);
      float sum = 0.0f;
      for (const auto& i : influences) {
        QVERIFY(i.weight > 0.0f);
        sum += i.weight;
      }
      QVERIFY(std::abs(sum - 1.0f) < 1e-5f);
      total += influences.size();
    }
    QVERIFY(total > n);  // joints blend somewhere
  }

  void bindPoseSkinsToTheRestMesh() {
    player::AvatarEvaluator evaluator(avatar_, nullptr);
    model::AvatarFrame frame = model::restFrame(avatar_);
    const auto joints = modelOf(rig_->skeleton, body::restPose(rig_->skeleton));
    evaluator.evaluate(nullptr, joints, frame);
    const model::AvatarFrame rest = model::restFrame(avatar_);
    float worst = 0.0f;
    for (std::size_t m = 0; m < frame.meshes.size(); ++m)
      for (std::size_t v = 0; v < frame.meshes[m].positions.size(); ++v)
        worst = std::max(worst, glm::length(frame.meshes[m].positions[v] - rest.meshes[m].positions[v]));
    QVERIFY2(worst < 1e-5f, qPrintable(QString("bind pose moved a vertex by %1 m").arg(worst)));
  }

  void theThighDoesNotMoveTheHand() {
    auto pose = body::restPose(rig_->skeleton);
    const std::size_t thigh = *rig_->skeleton.find("thigh_left");
    pose[thigh].rotation = glm::angleAxis(glm::radians(60.0f), glm::vec3(1, 0, 0));
    player::AvatarEvaluator evaluator(avatar_, nullptr);
    model::AvatarFrame frame = model::restFrame(avatar_);
    evaluator.evaluate(nullptr, modelOf(rig_->skeleton, pose), frame);
    const auto& rest = avatar_.findMesh(rig_->mesh)->mesh.positions;
    const auto& moved = frame.meshes[0].positions;
    std::size_t handVertices = 0, legMoved = 0;
    for (std::size_t v = 0; v < rest.size(); ++v) {
      for (const char* side : {"wrist_left", "wrist_right"})
        if (glm::length(rest[v] - rig_->markers.at(side)) < 0.12f && std::abs(rest[v].x) > std::abs(rig_->markers.at(side).x) - 0.02f) {
          ++handVertices;
          QVERIFY2(glm::length(moved[v] - rest[v]) < 1e-6f, qPrintable(QString("hand vertex %1 moved %2 m").arg(v).arg(glm::length(moved[v] - rest[v]))));
        }
      if (glm::length(rest[v] - rig_->markers.at("knee_left")) < 0.09f) legMoved += glm::length(moved[v] - rest[v]) > 0.1f;
    }
    QVERIFY(handVertices > 200);
    QVERIFY(legMoved > 20);  // and the knee did swing forward
  }

  void dualQuaternionsKeepATwistedForearmsVolume() {
    Cylinder arm;
    // The wrist twists 170° about the forearm's axis.
    const std::vector<glm::mat4> matrices = {glm::mat4(1.0f),
                                             glm::rotate(glm::mat4(1.0f), glm::radians(170.0f), glm::vec3(1, 0, 0))};
    std::vector<glm::vec3> lbs(arm.positions.size()), dqs(arm.positions.size()), nl(arm.positions.size()), nd(arm.positions.size());
    QVERIFY((body::SkinningJob{matrices, &arm.weights, arm.positions, arm.normals, lbs, nl}.run(body::SkinningMethod::LinearBlend)));
    QVERIFY((body::SkinningJob{matrices, &arm.weights, arm.positions, arm.normals, dqs, nd}.run(body::SkinningMethod::DualQuaternion)));
    const float r0 = Cylinder::radiusAtMiddle(arm.positions);
    const float rl = Cylinder::radiusAtMiddle(lbs), rd = Cylinder::radiusAtMiddle(dqs);
    qInfo("twisted 170°: rest radius %.3f, linear blend %.3f, dual quaternion %.3f", double(r0), double(rl), double(rd));
    QVERIFY(rl < 0.3f * r0);   // the candy wrapper
    QVERIFY(rd > 0.97f * r0);  // kept
  }

  // Every path agrees with the scalar one, with either method, in place or not; the dual quaternions' joints
  // often lie in opposite hemispheres, and the batches' last entries (past a multiple of eight,
  // which the AVX2 path skins alone) are included.
  void simdPathsAgree_data() {
    QTest::addColumn<std::size_t>("joints");
    QTest::addColumn<std::size_t>("run");
    // 12 joints: the dual quaternions' hemispheres come from the frame's table of joint pairs;
    // 150: too many for the table, tested per vertex. Runs of 21 vertices with one count give
    // batches of consecutive vertices (loaded eight at a time) broken where the runs end.
    QTest::newRow("table, scattered") << std::size_t(12) << std::size_t(1);
    QTest::newRow("table, runs") << std::size_t(12) << std::size_t(21);
    QTest::newRow("per vertex, runs") << std::size_t(150) << std::size_t(21);
  }
  void simdPathsAgree() {
    QFETCH(std::size_t, joints);
    QFETCH(std::size_t, run);
    const RandomSkin skin(3, joints, 1000, 1, 5, 0.2f, run);
    for (std::size_t k = 0; k < 4; ++k) QVERIFY(!skin.weights.batches[k].vertices.empty());
    // A path this CPU lacks falls back to its best, so asking for every one is safe anywhere.
    const body::SimdPath paths[4] = {body::SimdPath::Scalar, body::SimdPath::Sse2, body::SimdPath::Avx2, body::SimdPath::Avx512};
    for (const auto method : {body::SkinningMethod::LinearBlend, body::SkinningMethod::DualQuaternion}) {
      std::vector<glm::vec3> p[4], n[4];
      for (int i = 0; i < 4; ++i) {
        QVERIFY(skin.skin(method, paths[i], 1, p[i], n[i]));
        // In place (as the player skins), the same to the bit: each vertex is read before it
        // is written.
        std::vector<glm::vec3> q = skin.positions, m = skin.normals;
        QVERIFY((body::SkinningJob{skin.matrices, &skin.weights, q, m, q, m}.run(method, paths[i], 1)));
        QVERIFY(std::memcmp(q.data(), p[i].data(), q.size() * sizeof(glm::vec3)) == 0);
        QVERIFY(std::memcmp(m.data(), n[i].data(), m.size() * sizeof(glm::vec3)) == 0);
        // With a palette prepared once for several jobs (as the player prepares one per frame
        // for the skin and its garments), with or without its table of joint pairs: the same.
        for (const bool table : {false, true}) {
          body::SkinningPalette palette;
          palette.prepare(skin.matrices, method == body::SkinningMethod::DualQuaternion, table);
          std::vector<glm::vec3> pp(q.size()), pn(q.size());
          QVERIFY((body::SkinningJob{skin.matrices, &skin.weights, skin.positions, skin.normals, pp, pn, &palette}.run(method, paths[i], 1)));
          for (std::size_t v = 0; v < pp.size(); ++v) QVERIFY(glm::length(pp[v] - p[i][v]) < 1e-5f && glm::length(pn[v] - n[i][v]) < 1e-5f);
        }
      }
      for (std::size_t v = 0; v < skin.positions.size(); ++v)
        for (int i = 1; i < 4; ++i) {
          QVERIFY2(glm::length(p[i][v] - p[0][v]) < 1e-5f, qPrintable(QString("vertex %1 on path %2").arg(v).arg(i)));
          QVERIFY(glm::length(n[i][v] - n[0][v]) < 1e-5f);
        }
    }
  }

  // A large mesh is skinned on every core, each thread a share of every batch: the result must
  // be the one thread's to the bit, on each path and with either method.
  void sharedAmongThreadsTheSameToTheBit() {
    const RandomSkin skin(5, 30, body::kParallelSkinningVertices + 1001, 7, 11, 0.3f);
    const std::size_t bytes = skin.positions.size() * sizeof(glm::vec3);
    for (const auto method : {body::SkinningMethod::LinearBlend, body::SkinningMethod::DualQuaternion})
      for (const auto path : {body::SimdPath::Scalar, body::SimdPath::Sse2, body::SimdPath::Avx2, body::SimdPath::Avx512}) {
        std::vector<glm::vec3> p1, n1, p3, n3, pAuto, nAuto;
        QVERIFY(skin.skin(method, path, 1, p1, n1));
        QVERIFY(skin.skin(method, path, 3, p3, n3));
        QVERIFY(skin.skin(method, path, 0, pAuto, nAuto));
        QVERIFY(std::memcmp(p1.data(), p3.data(), bytes) == 0 && std::memcmp(n1.data(), n3.data(), bytes) == 0);
        QVERIFY(std::memcmp(p1.data(), pAuto.data(), bytes) == 0 && std::memcmp(n1.data(), nAuto.data(), bytes) == 0);
      }
  }

  // The clothes are shells over the skin, skinned with its weights: through the CMU walk each
  // garment vertex stays in front of the skin vertex it was made from, along that vertex's
  // normal, by close to its offset — no skin pokes through a shirt or trousers.
  void theClothesFollowTheBody() {
    auto walk = capture("BVH/01_01.bvh");
    QVERIFY2(walk.ok(), walk.ok() ? "" : walk.error().message.c_str());
    QCOMPARE(rig_->shells.size(), std::size_t(3));  // the shirt, the trousers and the scarf
    player::AvatarEvaluator evaluator(avatar_, nullptr);
    model::AvatarFrame frame = model::restFrame(avatar_);
    const std::size_t skin = *avatar_.meshIndex(rig_->mesh);
    std::vector<glm::mat4> joints(rig_->skeleton.size());
    float nearest = 1.0f, farthest = 0.0f;
    for (std::size_t f = 0; f < walk->frameCount(); f += 15) {
      body::localToModel(rig_->skeleton, walk->frame(f), joints);
      evaluator.evaluate(nullptr, joints, frame);
      for (const body::SkinnedShell& shell : rig_->shells) {
        if (shell.mesh == "scarf") continue;  // carried from its band and tops, not offset from the skin under it
        const auto& garment = frame.meshes[*avatar_.meshIndex(shell.mesh)];
        const auto& restGarment = avatar_.findMesh(shell.mesh)->mesh.positions;
        const auto& restSkin = avatar_.meshAt(skin)->mesh.positions;
        for (std::size_t v = 0; v < garment.positions.size(); ++v) {
          const std::uint32_t under = shell.source[v];
          // How far in front of the skin, along the skin's normal, relative to the rest offset
          // (hem vertices, drawn along the skin to the hem line, have no normal offset to keep).
          const float rest = glm::dot(restGarment[v] - restSkin[under], avatar_.meshAt(skin)->mesh.normals[under]);
          if (rest < 1e-3f) continue;
          const float now = glm::dot(garment.positions[v] - frame.meshes[skin].positions[under], frame.meshes[skin].normals[under]);
          nearest = std::min(nearest, now / rest), farthest = std::max(farthest, now / rest);
        }
      }
    }
    qInfo("garment offset through the walk: %.2f..%.2f of rest", double(nearest), double(farthest));
    QVERIFY2(nearest > 0.3f, qPrintable(QString("a garment sinks to %1 of its offset").arg(nearest)));
  }

  // No skin triangle turns inside out (as play --metrics counts them) in any frame, at 30 fps,
  // of the CMU walk (01_01), the CMU capture 01_03 or the whole boxing capture, whose last
  // seconds crouch, sit and press the arms to the chest. Before body::FoldRelaxation untangled
  // what smoothing and the rebuild leave where flesh presses flesh (the back of a knee in the
  // deep crouch, the armpit's apex), and screened a triangle by every bone its corners have (a
  // knuckle a tenth carried by the forearm had been passed as still while the wrist bent):
  // 01_03 turned some over in 68 of its 1,128 frames (at most 9), the boxing capture in 104 of
  // 921 (at most 6).
  void noSkinTurnsInsideOutThroughTheCaptures() {
    player::AvatarEvaluator evaluator(avatar_, nullptr);
    player::PerformanceMetrics metrics(avatar_);
    model::AvatarFrame frame = model::restFrame(avatar_);
    std::vector<body::JointPose> pose(rig_->skeleton.size());
    std::vector<glm::mat4> joints(rig_->skeleton.size());
    QStringList folded;
    for (const char* name : {"BVH/01_01.bvh", "BVH/01_03.bvh", "BVH/Boxing_Toes.bvh"}) {
      auto retargeted = capture(name);
      QVERIFY2(retargeted.ok(), retargeted.ok() ? "" : retargeted.error().message.c_str());
      const body::Clip& clip = *retargeted;
      std::size_t frames = 0, most = 0, foldedFrames = 0;
      for (int i = 0; float(i) / 30.0f <= clip.duration(); ++i, ++frames) {
        const float seconds = float(i) / 30.0f;
        clip.sample(seconds, pose);
        body::poseBody(rig_->skeleton, rig_->shoulders, pose, joints);
        evaluator.evaluate(nullptr, joints, frame);
        metrics.record(double(seconds), frame, joints);
        const std::size_t n = metrics.frames().back().invertedTriangles.value_or(0);
        most = std::max(most, n), foldedFrames += n > 0;
        if (n && folded.size() < 20) folded << QString("%1: %2 at %3 s").arg(name).arg(n).arg(double(seconds), 0, 'f', 2);
      }
      qInfo("%-20s %zu frames: skin inside out in %zu, at most %zu triangles", name, frames, foldedFrames, most);
    }
    QVERIFY2(folded.isEmpty(), qPrintable("skin triangles inside out: " + folded.join(", ")));
  }

  // An arm reaching forward across the chest drags the armpit's skin, blended half the arm's
  // way, in front of the chest's: in the demo's boxing video (Boxing_Toes 2–8 s, make demo's
  // out/boxing.mp4) the left punch at 5.78 s turned 59 skin triangles inside out, and the
  // folded sheet pushed the skin out through the shirt. Smoothing cannot open such a fold;
  // body::FoldRelaxation rebuilds it from its rest shape. At the punch no skin triangle is
  // inside out (every frame of the video is in noSkinTurnsInsideOutThroughTheCaptures), and the
  // shirt stays in front of the skin it was made from.
  void theArmpitOpensAsTheArmReachesForward() {
    auto boxing = capture("BVH/Boxing_Toes.bvh");
    QVERIFY2(boxing.ok(), boxing.ok() ? "" : boxing.error().message.c_str());
    player::AvatarEvaluator evaluator(avatar_, nullptr);
    player::PerformanceMetrics metrics(avatar_);
    model::AvatarFrame frame = model::restFrame(avatar_);
    std::vector<body::JointPose> pose(rig_->skeleton.size());
    std::vector<glm::mat4> joints(rig_->skeleton.size());
    boxing->sample(5.78f, pose);
    body::poseBody(rig_->skeleton, rig_->shoulders, pose, joints);
    evaluator.evaluate(nullptr, joints, frame);
    metrics.record(5.78, frame, joints);
    QCOMPARE(metrics.frames().back().invertedTriangles.value_or(0), std::size_t(0));
    const std::size_t skin = *avatar_.meshIndex(rig_->mesh);
    const body::SkinnedShell& shirt = *std::find_if(rig_->shells.begin(), rig_->shells.end(), [](const auto& s) { return s.mesh == "shirt"; });
    const auto& garment = frame.meshes[*avatar_.meshIndex(shirt.mesh)].positions;
    const auto& restShirt = avatar_.findMesh(shirt.mesh)->mesh.positions;
    const geometry::Mesh& restSkin = avatar_.meshAt(skin)->mesh;
    // The skin's normals as posed: from its faces, the skinned normals being those before the fold opened.
    model::updateNormals(frame, skin);
    const model::MeshFrame& skinNow = frame.meshes[skin];
    float nearest = 1.0f;
    for (std::size_t v = 0; v < garment.size(); ++v) {
      const std::uint32_t under = shirt.source[v];
      const float rest = glm::dot(restShirt[v] - restSkin.positions[under], restSkin.normals[under]);
      if (rest < 1e-3f) continue;
      nearest = std::min(nearest, glm::dot(garment[v] - skinNow.positions[under], skinNow.normals[under]) / rest);
    }
    qInfo("the punch at 5.78 s: the shirt at least %.2f of its offset in front of the skin", double(nearest));
    // Folded, the skin stood 0.37 of the offset out through the shirt; rebuilt, the shirt keeps 0.30.
    QVERIFY2(nearest > 0.2f, qPrintable(QString("the shirt sinks to %1 of its offset over the skin").arg(nearest)));
  }

  // The shoulders hold through every sample gesture and the captures: the skin round each
  // shoulder joint keeps its volume, the deltoid over the upper arm's bone and the armpit under
  // it (PerformanceMetrics::shoulderVolume). Issue 18 asks for 85 % at the wave's stroke and the
  // CMU clips' extremes; the sample keeps 100 % at the wave's stroke, 94 % through the CMU walk
  // (01_01) and 95 % through 01_03 (the arms raised forward overhead), 84 % in the boxing guard
  // of assimp-testmodels' Boxing_Toes (the arms forward and across, the chest and the arm pressed
  // together), so this holds 85 % and 80 % there. Before the shoulder was rebuilt (joint at the
  // skin, no girdle, linear blending) the wave read 0.77 and the guard 0.59; before the
  // corrective of body::ShoulderVolume, 0.84 and 0.68; before it split the shoulder over and
  // under the bone rather than the joint's height and repeated its swell, 0.90, 0.86 (01_01),
  // 0.84 (01_03) and 0.73. And the skin does not turn inside out
  // (PerformanceMetrics::invertedTriangles): before the skin weights were fitted by area and
  // body::FoldRelaxation opened the creases, the walk folded 251 triangles under the chin.
  void theShouldersHoldTheirVolume() {
    std::vector<std::pair<std::string, body::Clip>> clips;
    for (const auto& entry : fs::directory_iterator(test::sourcePath("samples/motions"))) {
      if (entry.path().extension() != ".xml") continue;
      auto gesture = body::loadKeyframedClip(entry.path(), rig_->skeleton);
      QVERIFY2(gesture.ok(), gesture.ok() ? "" : gesture.error().message.c_str());
      clips.emplace_back(entry.path().stem().string(), std::move(gesture->clip));
    }
    for (const char* name : {"BVH/01_01.bvh", "BVH/01_03.bvh", "BVH/Boxing_Toes.bvh"}) {
      auto retargeted = capture(name);
      QVERIFY2(retargeted.ok(), retargeted.ok() ? "" : retargeted.error().message.c_str());
      clips.emplace_back(name, std::move(retargeted).value());
    }
    player::AvatarEvaluator evaluator(avatar_, nullptr);
    player::PerformanceMetrics metrics(avatar_);
    model::AvatarFrame frame = model::restFrame(avatar_);
    std::vector<glm::mat4> joints(rig_->skeleton.size());
    QStringList failures;
    std::vector<body::JointPose> pose;
    for (const auto& [name, clip] : clips) {
      // Sixty frames of a gesture; every frame a 30 fps video shows of a capture, so its extremes are in.
      const bool isCapture = name.starts_with("BVH/");
      const std::size_t step = isCapture ? std::max<std::size_t>(1, std::size_t(std::lround(1.0 / 30.0 / clip.frameTime)))
                                       : std::max<std::size_t>(1, clip.frameCount() / 60);
      float smallest = 1e9f;
      std::size_t inverted = 0;
      for (std::size_t f = 0; f < clip.frameCount(); f += step) {
        const auto sample = clip.frame(f);
        pose.assign(sample.begin(), sample.end());
        body::poseBody(rig_->skeleton, rig_->shoulders, pose, joints);
        evaluator.evaluate(nullptr, joints, frame);
        metrics.record(double(f), frame, joints);
        for (const auto& side : metrics.frames().back().shoulderVolume)
          if (side) smallest = std::min(smallest, *side);
        inverted = std::max(inverted, metrics.frames().back().invertedTriangles.value_or(0));
      }
      qInfo("%-22s smallest shoulder volume %.2f of rest, at most %zu skin triangles inverted", name.c_str(), double(smallest), inverted);
      const float least = name == "BVH/Boxing_Toes.bvh" ? 0.80f : 0.85f;
      if (smallest < least) failures << QString("%1: %2 of rest").arg(name.c_str()).arg(double(smallest), 0, 'f', 2);
      // No skin turned inside out: none in a gesture (curled fingers too), the walk or the
      // boxing (46 in these frames of it before FoldRelaxation rebuilt the folds smoothing
      // cannot open, 5 before it untangled where flesh presses flesh).
      if (inverted > 0) failures << QString("%1: %2 triangles inside out").arg(name.c_str()).arg(inverted);
    }
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join("; ")));
  }

  // Each finger's bones run through the middle of the mesh's finger (body::addFingerMarkers):
  // the skin nearest a finger's bones is centred on them, within 4 mm, on either hand. The
  // template alone put them on a straight line from wrist to fingertip, spread by fixed shares
  // of the hand: 1.0–3.1 cm off, more than a finger is thick, so a curled finger bent about a
  // point outside itself.
  void theFingerBonesLieInTheFingers() {
    const geometry::Mesh& skin = avatar_.meshAt(*avatar_.meshIndex(rig_->mesh))->mesh;
    const auto& sk = rig_->skeleton;
    std::vector<glm::mat4> world(sk.size());
    body::localToModel(sk, body::restPose(sk), world);
    const auto at = [&](std::size_t j) { return glm::vec3(world[j][3]); };
    const auto toSegment = geometry::distanceToSegment;
    std::vector<std::pair<std::size_t, std::size_t>> bones;  // every bone: joint, child
    for (std::size_t j = 0; j < sk.size(); ++j)
      if (sk.joints[j].parent >= 0) bones.emplace_back(std::size_t(sk.joints[j].parent), j);
    for (const char* side : {"_left", "_right"})
      for (const char* finger : {"thumb", "index", "middle", "ring", "pinky"}) {
        const std::string f = finger;
        const std::size_t first = *sk.find(f + "_01" + side), last = *sk.find(f + "_end" + side);
        glm::vec3 centre(0.0f);
        std::size_t count = 0;
        for (const glm::vec3& p : skin.positions) {
          if (glm::distance(p, at(first)) > 0.12f) continue;
          float nearest = 1e9f;
          std::size_t owner = 0;
          for (const auto& [a, b] : bones)
            if (const float d = toSegment(p, at(a), at(b)); d < nearest) nearest = d, owner = a;
          if (owner >= first && owner < last) centre += p, ++count;  // a chain's joints are consecutive
        }
        QVERIFY2(count > 20, (f + side).c_str());
        centre /= float(count);
        float off = 1e9f;
        for (std::size_t j = first; j < last; ++j) off = std::min(off, toSegment(centre, at(j), at(j + 1)));
        qInfo("%s%s: %zu skin vertices, centred %.1f mm from the bones", finger, side, count, double(off * 1000));
        QVERIFY2(off < 0.004f, (f + side).c_str());
      }
  }

  // A gesture's curled fingers (flex="…", about the axis across the palm) close into the palm
  // side by side: at point's stroke the index is the one finger out, the others' tips have come
  // back toward the wrist, and no finger has swung across its neighbour — read across the palm,
  // the tips keep the order of the knuckles. (Keyed as Euler angles about x, as these clips once
  // were, the middle finger crossed over the index and 77 skin triangles turned inside out.)
  void theCurledFingersCloseIntoThePalm() {
    auto point = body::loadKeyframedClip(test::sourcePath("samples/motions/point.xml"), rig_->skeleton);
    QVERIFY2(point.ok(), point.ok() ? "" : point.error().message.c_str());
    const auto& sk = rig_->skeleton;
    const std::size_t stroke = std::size_t(std::lround(point->phases.at("stroke") / point->clip.frameTime));
    const auto sample = point->clip.frame(stroke);
    std::vector<body::JointPose> pose(sample.begin(), sample.end());
    std::vector<glm::mat4> world(sk.size());
    body::poseBody(sk, rig_->shoulders, pose, world);
    const auto at = [&](const std::string& name) { return glm::vec3(world[*sk.find(name)][3]); };
    const glm::vec3 wrist = at("hand_right");
    const float index = glm::distance(at("index_end_right"), wrist);
    const glm::vec3 across = glm::normalize(at("index_01_right") - at("pinky_01_right"));
    float previous = glm::dot(at("index_end_right") - wrist, across);
    for (const char* finger : {"middle", "ring", "pinky"}) {
      const std::string f = finger;
      const float reach = glm::distance(at(f + "_end_right"), wrist), rest = glm::distance(at(f + "_01_right"), wrist);
      qInfo("%-6s tip %.1f cm from the wrist (the index %.1f, its own knuckle %.1f)", finger, double(reach * 100), double(index * 100), double(rest * 100));
      QVERIFY2(reach < index - 0.03f, finger);  // curled back, well short of the pointing index
      QVERIFY2(reach < rest + 0.01f, finger);   // the tip folded back over its knuckle
      const float side = glm::dot(at(f + "_end_right") - wrist, across);
      QVERIFY2(side < previous + 0.004f, finger);  // not across the finger before it
      previous = side;
    }
  }

  // flex closes a hand toward its palm, on either side: with the arms hanging in the standing
  // pose the palms face the thighs and a little back, so a hand half closed (30° at each
  // finger joint) brings every fingertip in toward the body's midline and back, by the same on
  // both sides; a negative flex (the claw of a hand bent back) carries them out and forward.
  void aHandClosesTowardItsPalm() {
    std::string halfClosed;
    for (const char* side : {"_left", "_right"})
      for (const char* finger : {"index", "middle", "ring", "pinky"})
        for (const char* bone : {"_01", "_02", "_03"}) halfClosed += std::string("<joint name=\"") + finger + bone + side + "\" flex=\"30\"/>";
    const auto [open, closed] = standingAndKeyed(halfClosed);
    const auto& sk = rig_->skeleton;
    for (const char* side : {"_left", "_right"}) {
      const float inward = std::string(side) == "_left" ? -1.0f : 1.0f;  // the avatar's left is +x
      for (const char* finger : {"index", "middle", "ring", "pinky"}) {
        const std::size_t tip = *sk.find(std::string(finger) + "_end" + side);
        const float moved = (closed[tip][3].x - open[tip][3].x) * inward;
        const float back = open[tip][3].z - closed[tip][3].z;  // the avatar faces +z
        qInfo("%s%s: the tip moves %.1f cm in, %.1f cm back", finger, side, double(moved * 100), double(back * 100));
        QVERIFY2(moved > 0.0f && back > 0.015f, (std::string(finger) + side).c_str());
      }
    }
  }

  // The thumb flexes across the palm, not along the fingers' axis: it leaves the hand apart
  // from the fingers, turned about 90° from them, and bent about their axis it swung off beside
  // the index (the "finger gun" of point.xml). Folded at its three joints, on either hand, its
  // tip comes over the palm to the middle and ring fingers' knuckles; bent back at its base,
  // away from both. And it turns about its carpometacarpal, inside the thenar
  // (body::fitFingersToMesh): flexed 40° there, or folded, no skin of the palm turns inside out.
  // With the base at the web beside the index knuckle, 40° turned 340 triangles.
  void theThumbFoldsAcrossThePalm() {
    const auto& sk = rig_->skeleton;
    const auto thumbs = [](int base, int middle, int tip) {
      std::string joints;
      for (const std::string side : {"_left", "_right"})
        for (const auto& [joint, degrees] : {std::pair{"thumb_01", base}, std::pair{"thumb_02", middle}, std::pair{"thumb_03", tip}})
          joints += std::string("<joint name=\"") + joint + side + "\" flex=\"" + std::to_string(degrees) + "\"/>";
      return joints;
    };
    const auto [rest, folded] = standingAndKeyed(thumbs(30, 30, 30));
    const auto based = standingAndKeyed(thumbs(40, 0, 0))[1];
    const auto back = standingAndKeyed(thumbs(-40, 0, 0))[1];
    for (const char* side : {"_left", "_right"}) {
      const std::string s = side;
      const std::size_t tip = *sk.find("thumb_end" + s);
      for (const char* knuckle : {"middle_01", "ring_01"}) {
        const std::size_t k = *sk.find(knuckle + s);
        const auto gap = [&](const std::vector<glm::mat4>& w) { return glm::distance(glm::vec3(w[tip][3]), glm::vec3(w[k][3])); };
        qInfo("thumb%s to %s: %.1f cm at rest, %.1f folded 30/30/30, %.1f bent back 40", side, knuckle, double(100 * gap(rest)),
              double(100 * gap(folded)), double(100 * gap(back)));
        QVERIFY2(gap(folded) < gap(rest) - 0.03f, (s + " " + knuckle).c_str());
        QVERIFY2(gap(back) > gap(rest) + 0.01f, (s + " " + knuckle).c_str());
      }
    }
    player::AvatarEvaluator evaluator(avatar_, nullptr);
    player::PerformanceMetrics metrics(avatar_);
    model::AvatarFrame frame = model::restFrame(avatar_);
    for (const auto* pose : {&based, &folded}) {
      evaluator.evaluate(nullptr, *pose, frame);
      metrics.record(0.0, frame, *pose);
      const std::size_t inverted = metrics.frames().back().invertedTriangles.value_or(0);
      qInfo("thumbs %s: %zu skin triangles inside out", pose == &based ? "flexed 40 at the base" : "folded 30/30/30", inverted);
      QCOMPARE(inverted, std::size_t(0));
    }
  }

  // flex is for the fingers and the thumb; on an arm it is refused, by the element's line.
  void flexOffTheHandIsRefused() {
    QTemporaryDir dir;
    const fs::path file = fs::path(dir.path().toStdString()) / "bad.xml";
    std::ofstream(file) << "<gesture-clip version=\"1\" name=\"bad\" function=\"point\">\n"
                           "  <key time=\"0\"/>\n"
                           "  <key time=\"1\"><joint name=\"forearm_right\" flex=\"40\"/></key>\n"
                           "</gesture-clip>\n";
    auto clip = body::loadKeyframedClip(file, rig_->skeleton);
    QVERIFY(!clip.ok());
    const std::string message = clip.error().message;
    QVERIFY2(message.find("bad.xml:3") != std::string::npos && message.find("forearm_right") != std::string::npos &&
                 message.find("finger") != std::string::npos,
             message.c_str());
  }

  // A crease that linear blending turns inside out is opened, and nothing else moves: with the
  // head bowed 35° the chin's underside folds into the throat; after body::FoldRelaxation no
  // watched triangle is inside out, only vertices round the fold have moved, none by more than a
  // centimetre, and a standing pose is left exactly as skinned.
  void theFoldUnderTheChinIsOpened() {
    const geometry::Mesh& skin = avatar_.meshAt(*avatar_.meshIndex(rig_->mesh))->mesh;
    body::FoldRelaxation folds(skin.positions, skin.triangles, rig_->weights);
    QVERIFY(folds.watched() > 1000 && folds.watched() < skin.triangles.size());
    player::AvatarEvaluator evaluator(avatar_, nullptr);
    evaluator.setLinearSkinningOnly(true);  // skinning alone, no corrective
    model::AvatarFrame frame = model::restFrame(avatar_);
    const std::size_t skinMesh = *avatar_.meshIndex(rig_->mesh);
    for (const float bow : {0.0f, 35.0f}) {
      std::vector<body::JointPose> pose = body::restPose(rig_->skeleton);
      pose[*rig_->skeleton.find("head")].rotation = glm::angleAxis(bow * kDegree, glm::vec3(1, 0, 0));
      std::vector<glm::mat4> joints(rig_->skeleton.size()), skinning(rig_->skeleton.size());
      body::poseBody(rig_->skeleton, rig_->shoulders, pose, joints);
      for (std::size_t j = 0; j < joints.size(); ++j) skinning[j] = joints[j] * rig_->inverseBind[j];
      evaluator.evaluate(nullptr, joints, frame);
      const std::vector<glm::vec3> skinned = frame.meshes[skinMesh].positions;
      std::vector<glm::vec3> opened = skinned;
      const std::size_t before = folds.inverted(skinning, skinned);
      // Screened by the skinned normals, as the evaluator runs it, the same vertices open the same way.
      std::vector<glm::vec3> screened = skinned;
      QCOMPARE(folds.apply(skinning, screened, frame.meshes[skinMesh].normals), std::size_t(0));
      QCOMPARE(folds.apply(skinning, opened), std::size_t(0));
      QVERIFY(screened == opened);
      QCOMPARE(folds.inverted(skinning, opened), std::size_t(0));
      std::vector<char> moved(skinned.size(), 0);
      for (std::uint32_t v : folds.moved()) moved[v] = 1;
      float most = 0.0f;
      std::size_t changed = 0;
      for (std::size_t v = 0; v < skinned.size(); ++v) {
        if (opened[v] == skinned[v]) continue;
        QVERIFY2(moved[v], "a vertex away from the fold moved");
        ++changed, most = std::max(most, glm::distance(opened[v], skinned[v]));
      }
      qInfo("head bowed %.0f°: %zu of %zu watched triangles inside out, opened by moving %zu vertices at most %.1f mm", double(bow), before,
            folds.watched(), changed, double(most) * 1e3);
      if (bow == 0.0f) {
        QCOMPARE(before, std::size_t(0));
        QCOMPARE(changed, std::size_t(0));
      } else {
        QVERIFY(before > 0);
        QVERIFY(changed > 0 && changed < 2000);
        QVERIFY(most < 0.01f);
      }
    }
  }

  // The skin over the shoulder is kept off the joint: with the arm brought forward and across
  // (the guard), no vertex it carries within ShoulderVolume::kFull of the joint lies nearer it
  // than at rest; it only ever moves a vertex outward, along the ray from the joint; and the
  // chest, neck and back, which the arm does not carry, are left as skinned.
  void theShoulderSkinStaysOffTheJoint() {
    const body::Skeleton& skeleton = rig_->skeleton;
    const geometry::Mesh& skin = avatar_.meshAt(*avatar_.meshIndex(rig_->mesh))->mesh;
    const auto& rest = skin.positions;
    const body::ShoulderVolume volume(rig_->shoulders, rig_->inverseBind, rest, skin.triangles, rig_->weights);
    QVERIFY(volume.vertices() > 200);
    const std::size_t upper = *skeleton.find("upperarm_right"), clavicle = *skeleton.find("clavicle_right");
    const std::size_t otherUpper = *skeleton.find("upperarm_left"), otherClavicle = *skeleton.find("clavicle_left");
    std::vector<body::JointPose> guard = body::restPose(skeleton);
    guard[upper].rotation = glm::angleAxis(-80.0f * kDegree, glm::vec3(1, 0, 0)) * glm::angleAxis(-40.0f * kDegree, glm::vec3(0, 1, 0));
    std::vector<glm::mat4> joints(skeleton.size());
    body::poseBody(skeleton, rig_->shoulders, guard, joints);
    std::vector<glm::mat4> skinning(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) skinning[j] = joints[j] * rig_->inverseBind[j];
    std::vector<glm::vec3> normals(rest.size(), glm::vec3(0, 1, 0)), skinned(rest.size()), skinnedNormals(rest.size());
    const body::SkinningJob job{skinning, &rig_->weights, rest, normals, skinned, skinnedNormals};
    QVERIFY(job.run(body::SkinningMethod::LinearBlend));
    std::vector<glm::vec3> corrected = skinned;
    volume.apply(joints, corrected);
    const glm::vec3 centre(joints[upper][3]), restCentre(glm::inverse(rig_->inverseBind[upper])[3]);
    std::size_t moved = 0, sunk = 0;
    float most = 0.0f;
    for (std::uint32_t v = 0; v < rest.size(); ++v) {
      float carried = 0.0f, carriedByTheOther = 0.0f;
      for (const body::Influence& in : rig_->weights.of(v)) {
        if (in.joint == upper || in.joint == clavicle) carried += in.weight;
        if (in.joint == otherUpper || in.joint == otherClavicle) carriedByTheOther += in.weight;
      }
      if (corrected[v] != skinned[v]) {
        ++moved;
        QVERIFY2(carried > 0.0f, "a vertex the turned shoulder does not carry moved");
        // The resting shoulder's skin (a trace of the other's weight diffuses across the back)
        // stays where it was skinned.
        if (carriedByTheOther >= carried) QVERIFY2(glm::distance(corrected[v], skinned[v]) < 1e-4f, "the shoulder at rest moved");
        // Outward along the ray from the joint (a move of a hundredth of a millimetre is
        // rounding).
        const glm::vec3 before = skinned[v] - centre, after = corrected[v] - centre;
        if (glm::distance(after, before) > 1e-5f) {
          QVERIFY(glm::length(after) > glm::length(before));
          QVERIFY(glm::dot(glm::normalize(before), glm::normalize(after)) > 0.9999f);
        }
        most = std::max(most, glm::distance(corrected[v], skinned[v]));
      }
      const float restDistance = glm::distance(rest[v], restCentre);
      if (carried >= 0.5f && restDistance < body::ShoulderVolume::kFull && glm::distance(corrected[v], centre) < restDistance - 1e-4f) ++sunk;
    }
    qInfo("the guard: %zu vertices moved back out, at most %.1f mm", moved, double(most) * 1e3);
    QVERIFY(moved > 0);
    QCOMPARE(sunk, std::size_t(0));
    QVERIFY(most < 0.03f);
    // At rest nothing moves.
    std::vector<glm::vec3> still(rest.begin(), rest.end());
    volume.apply(modelOf(skeleton, body::restPose(skeleton)), still);
    QVERIFY(std::equal(still.begin(), still.end(), rest.begin()));
  }

  // The shoulder girdle rises with an arm raised past 40° — a fifth of the rest of the
  // elevation — and the arm keeps the direction it was given: the elbow lands where the pose
  // points it, the shoulder joint a few centimetres higher.
  void theShoulderRisesWithTheArm() {
    const body::Skeleton& skeleton = rig_->skeleton;
    const std::size_t upper = *skeleton.find("upperarm_right"), fore = *skeleton.find("forearm_right");
    const std::size_t hand = *skeleton.find("hand_right");
    std::vector<body::JointPose> raised = body::restPose(skeleton);
    // The arm straight out to the side and up a little: the A-pose's 37° plus 70°.
    raised[upper].rotation = glm::angleAxis(-70.0f * kDegree, glm::vec3(0, 0, 1));
    std::vector<body::JointPose> alone = raised;
    std::vector<glm::mat4> withGirdle(skeleton.size()), armAlone(skeleton.size());
    body::poseBody(skeleton, rig_->shoulders, raised, withGirdle);
    body::localToModel(skeleton, alone, armAlone);
    auto direction = [&](const std::vector<glm::mat4>& m) { return glm::normalize(glm::vec3(m[hand][3]) - glm::vec3(m[fore][3])); };
    const float rise = withGirdle[upper][3].y - armAlone[upper][3].y;
    const float turned = std::acos(std::clamp(glm::dot(direction(withGirdle), direction(armAlone)), -1.0f, 1.0f));
    qInfo("arm raised to 107°: the shoulder rises %.1f mm, the forearm turns %.3f°", double(rise) * 1e3, double(turned / kDegree));
    QVERIFY2(rise > 0.01f && rise < 0.05f, qPrintable(QString("the shoulder rises %1 mm").arg(double(rise) * 1e3)));
    QVERIFY(turned < 0.1f * kDegree);
    QCOMPARE(body::ShoulderRhythm::clavicleElevation(30.0f * kDegree), 0.0f);
    // The arm at rest (hanging in the standing pose) leaves the girdle alone.
    std::vector<body::JointPose> hanging = body::restPose(skeleton), before = hanging;
    rig_->shoulders.apply(hanging);
    QVERIFY(hanging[upper].rotation == before[upper].rotation);
  }

  void retargetedHandFollowsTheCapturedPath() {
    auto motion = body::readBvh(dataFile("BVH/01_01.bvh"));
    QVERIFY(motion.ok());
    auto maps = body::loadJointMaps(avatar_.jointMaps());
    QVERIFY(maps.ok());
    const body::JointMap* map = body::chooseJointMap(*maps, motion->skeleton);
    QVERIFY(map);
    QCOMPARE(map->name, std::string("cmu"));
    const body::Clip source = motion->toClip();
    body::RetargetOptions keepHeading;
    keepHeading.faceForward = false;
    auto retargeted = body::retarget(motion->skeleton, source, rig_->skeleton, *map, keepHeading);
    QVERIFY2(retargeted.ok(), retargeted.ok() ? "" : retargeted.error().message.c_str());
    QVERIFY(retargeted->mappedJoints >= 20);

    const std::size_t sHand = *motion->skeleton.find("LeftHand"), tHand = *rig_->skeleton.find("hand_left");
    std::vector<glm::vec3> sourcePath, targetPath;
    std::vector<glm::mat4> sm(motion->skeleton.size()), tm(rig_->skeleton.size());
    for (std::size_t f = 0; f < source.frameCount(); f += 8) {
      body::localToModel(motion->skeleton, source.frame(f), sm);
      body::localToModel(rig_->skeleton, retargeted->clip.frame(f), tm);
      sourcePath.emplace_back(sm[sHand][3]);
      targetPath.emplace_back(tm[tHand][3]);
    }
    // Compare the paths' shapes: each relative to its own start, the source scaled by the
    // ratio of body sizes.
    float error = 0.0f, extent = 0.0f;
    for (std::size_t i = 0; i < sourcePath.size(); ++i) {
      const glm::vec3 s = (sourcePath[i] - sourcePath[0]) * retargeted->scale;
      const glm::vec3 t = targetPath[i] - targetPath[0];
      error += glm::dot(s - t, s - t);
      extent = std::max(extent, glm::length(s));
    }
    const float rms = std::sqrt(error / float(sourcePath.size()));
    qInfo("hand path: extent %.3f m, shape error rms %.3f m (%.1f%%)", double(extent), double(rms), double(100.0f * rms / extent));
    QVERIFY(extent > 0.2f);
    QVERIFY(rms < 0.1f * extent);
  }
};

QTEST_APPLESS_MAIN(TestBody)
#include "test_body.moc"
