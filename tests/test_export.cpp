// The glTF export as its users meet it: the Khronos validator finds no error; tinygltf and
// assimp read back the meshes, joints and morph targets with their names; the skeleton has the
// names and bone frames engines look for; the targets do what their names say (a left smile
// lifts the left mouth corner, jawOpen drops the chin); bad requests are refused cleanly.
#include <QImage>
#include <QtTest>

#include <cmath>
#include <set>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "cli_support.h"
#include "runtime/model/avatar.h"
#include "test_support.h"
#include "web_support.h"

using namespace avatara;

namespace {

// ARKit's 52 blend shapes, as Apple lists them.
const QStringList kArkit = {
    "eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft", "eyeSquintLeft", "eyeWideLeft",
    "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight", "eyeSquintRight", "eyeWideRight",
    "jawForward", "jawLeft", "jawRight", "jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthLeft", "mouthRight",
    "mouthSmileLeft", "mouthSmileRight", "mouthFrownLeft", "mouthFrownRight", "mouthDimpleLeft", "mouthDimpleRight",
    "mouthStretchLeft", "mouthStretchRight", "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper",
    "mouthPressLeft", "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft", "mouthUpperUpRight",
    "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight", "cheekPuff", "cheekSquintLeft",
    "cheekSquintRight", "noseSneerLeft", "noseSneerRight", "tongueOut"};
// Oculus's 15 visemes, in their order.
const QStringList kOculus = {"viseme_sil", "viseme_PP", "viseme_FF", "viseme_TH", "viseme_DD", "viseme_kk", "viseme_CH", "viseme_SS",
                             "viseme_nn", "viseme_RR", "viseme_aa", "viseme_E", "viseme_I", "viseme_O", "viseme_U"};
// The joints Mixamo rigs and Ready Player Me avatars have, which web players animate by name.
const QStringList kMixamoJoints = {
    "Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "HeadTop_End", "LeftEye", "RightEye",
    "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftHandThumb1", "LeftHandThumb2", "LeftHandThumb3",
    "LeftHandIndex1", "LeftHandIndex2", "LeftHandIndex3", "LeftHandMiddle1", "LeftHandMiddle2", "LeftHandMiddle3",
    "LeftHandRing1", "LeftHandRing2", "LeftHandRing3", "LeftHandPinky1", "LeftHandPinky2", "LeftHandPinky3",
    "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
    "RightShoulder", "RightArm", "RightForeArm", "RightHand", "RightHandThumb1", "RightHandIndex1", "RightHandMiddle1",
    "RightHandRing1", "RightHandPinky1", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"};

// An accessor's VEC3 values, dense or sparse.
std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
  std::vector<glm::vec3> out(a.count, glm::vec3(0.0f));
  const auto bytesOf = [&](int viewIndex, std::size_t offset) {
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(viewIndex)];
    return model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + offset;
  };
  if (a.bufferView >= 0) {
    const unsigned char* bytes = bytesOf(a.bufferView, a.byteOffset);
    const std::size_t stride = model.bufferViews[std::size_t(a.bufferView)].byteStride ? model.bufferViews[std::size_t(a.bufferView)].byteStride : 12;
    for (std::size_t i = 0; i < a.count; ++i) std::memcpy(&out[i], bytes + i * stride, 12);
  }
  if (a.sparse.isSparse) {
    const unsigned char* indices = bytesOf(a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset));
    const unsigned char* values = bytesOf(a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset));
    for (int k = 0; k < a.sparse.count; ++k) {
      std::uint32_t i = 0;
      if (a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) std::memcpy(&i, indices + 4 * k, 4);
      else {
        std::uint16_t s = 0;
        std::memcpy(&s, indices + 2 * k, 2);
        i = s;
      }
      std::memcpy(&out[i], values + 12 * std::size_t(k), 12);
    }
  }
  return out;
}

const tinygltf::Mesh* meshNamed(const tinygltf::Model& model, const std::string& name) {
  for (const tinygltf::Mesh& m : model.meshes)
    if (m.name == name) return &m;
  return nullptr;
}

QStringList targetNames(const tinygltf::Mesh& mesh) {
  QStringList names;
  const tinygltf::Value& list = mesh.extras.Get("targetNames");
  for (std::size_t i = 0; i < list.ArrayLen(); ++i) names << QString::fromStdString(list.Get(int(i)).Get<std::string>());
  return names;
}

glm::mat4 localMatrix(const tinygltf::Node& node) {
  glm::mat4 m(1.0f);
  if (node.translation.size() == 3) m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)
    m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2])));
  return m;
}

}  // namespace

class TestExport : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QString glb_;
  tinygltf::Model model_;
  std::optional<model::Avatar> avatar_;

 private slots:
  void initTestCase() {
    glb_ = dir_.filePath("sample.glb");
    const auto run = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--out", glb_});
    QVERIFY2(run.code == 0, run.err.constData());
    QCOMPARE(run.out.trimmed(), glb_.toUtf8());
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    QVERIFY2(loader.LoadBinaryFromFile(&model_, &error, &warning, glb_.toStdString()), error.c_str());
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY(avatar.ok());
    avatar_ = std::move(*avatar);
  }

  void theKhronosValidatorFindsNoError() {
    QVERIFY2(QFileInfo::exists(test::webFolder() + "/node_modules/gltf-validator"), "gltf-validator is missing: scripts/setup.sh installs it");
    const QJsonObject report = test::validateGltf(glb_);
    QVERIFY2(!report.contains("failure"), qPrintable(report["failure"].toString()));
    QCOMPARE(report["errors"].toInt(), 0);
    const QJsonObject info = report["info"].toObject();
    QVERIFY(info["hasMorphTargets"].toBool());
    QVERIFY(info["hasSkins"].toBool());
    QCOMPARE(info["maxInfluences"].toInt() <= 4, true);
  }

  void theSkeletonHasMixamoNamesUnderArmature() {
    QCOMPARE(model_.scenes.size(), std::size_t(1));
    const tinygltf::Node& root = model_.nodes[std::size_t(model_.scenes[0].nodes.at(0))];
    QCOMPARE(root.name, std::string("Armature"));
    QCOMPARE(model_.skins.size(), std::size_t(1));
    QStringList joints;
    for (int j : model_.skins[0].joints) joints << QString::fromStdString(model_.nodes[std::size_t(j)].name);
    for (const QString& name : kMixamoJoints) QVERIFY2(joints.contains(name), qPrintable(name + " is not a joint"));
    QCOMPARE(model_.nodes[std::size_t(model_.skins[0].skeleton)].name, std::string("Hips"));
    // Armature holds the skeleton's root and every skinned mesh.
    std::set<std::string> children;
    for (int c : root.children) children.insert(model_.nodes[std::size_t(c)].name);
    QVERIFY(children.count("Hips") && children.count("Head") && children.count("Body"));
  }

  void eachBoneRunsAlongItsJointsY() {
    // World matrices of the joints, from the node tree.
    std::vector<glm::mat4> world(model_.nodes.size(), glm::mat4(1.0f));
    std::vector<int> parent(model_.nodes.size(), -1);
    for (std::size_t n = 0; n < model_.nodes.size(); ++n)
      for (int c : model_.nodes[n].children) parent[std::size_t(c)] = int(n);
    std::function<glm::mat4(std::size_t)> worldOf = [&](std::size_t n) {
      return parent[n] < 0 ? localMatrix(model_.nodes[n]) : worldOf(std::size_t(parent[n])) * localMatrix(model_.nodes[n]);
    };
    const auto find = [&](const std::string& name) {
      for (std::size_t n = 0; n < model_.nodes.size(); ++n)
        if (model_.nodes[n].name == name) return n;
      return std::size_t(-1);
    };
    for (const auto& [from, to] : {std::pair{"LeftArm", "LeftForeArm"}, {"LeftForeArm", "LeftHand"}, {"RightUpLeg", "RightLeg"},
                                   {"Spine", "Spine1"}, {"Neck", "Head"}, {"LeftHandIndex1", "LeftHandIndex2"}}) {
      const glm::mat4 a = worldOf(find(from)), b = worldOf(find(to));
      const glm::vec3 childInParent = glm::vec3(glm::inverse(a) * b[3]);
      QVERIFY2(childInParent.y > 0.0f && std::hypot(childInParent.x, childInParent.z) < 1e-4f * std::max(1.0f, childInParent.y),
               qPrintable(QString("%1 → %2 lies at %3 %4 %5 in %1's frame").arg(from, to).arg(childInParent.x).arg(childInParent.y).arg(childInParent.z)));
    }
    // The inverse bind matrices undo the joints' rest frames: bound at rest, a skin stays put.
    const tinygltf::Accessor& ibm = model_.accessors[std::size_t(model_.skins[0].inverseBindMatrices)];
    const tinygltf::BufferView& view = model_.bufferViews[std::size_t(ibm.bufferView)];
    for (std::size_t j = 0; j < model_.skins[0].joints.size(); ++j) {
      glm::mat4 inverseBind;
      std::memcpy(glm::value_ptr(inverseBind), model_.buffers[0].data.data() + view.byteOffset + ibm.byteOffset + 64 * j, 64);
      const glm::mat4 identity = worldOf(std::size_t(model_.skins[0].joints[j])) * inverseBind;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) QVERIFY(std::fabs(identity[c][r] - (c == r ? 1.0f : 0.0f)) < 1e-4f);
    }
  }

  void everyMorphingMeshListsTheSameTargetsAndTheBodyNone() {
    const tinygltf::Mesh* head = meshNamed(model_, "Head");
    const tinygltf::Mesh* body = meshNamed(model_, "Body");
    QVERIFY(head && body);
    QVERIFY(body->primitives[0].targets.empty());
    const QStringList names = targetNames(*head);
    QCOMPARE(names.mid(0, 15), kOculus);
    for (const QString& shape : kArkit) QVERIFY2(names.contains(shape), qPrintable(shape + " is missing"));
    QVERIFY(names.contains("avatara_viseme_01") && names.contains("avatara_viseme_20"));
    QVERIFY(names.contains("avatara_expression_joy") && names.contains("avatara_expression_surprise"));
    QCOMPARE(qsizetype(head->primitives[0].targets.size()), names.size());
    int morphing = 0;
    for (const tinygltf::Mesh& m : model_.meshes) {
      if (m.primitives[0].targets.empty()) continue;
      ++morphing;
      QCOMPARE(targetNames(m), names);
      QCOMPARE(m.weights.size(), std::size_t(names.size()));
      // Each target's accessors carry its name too.
      for (qsizetype t = 0; t < names.size(); ++t)
        QCOMPARE(QString::fromStdString(model_.accessors[std::size_t(m.primitives[0].targets[std::size_t(t)].at("POSITION"))].name), names[t]);
    }
    QVERIFY(morphing >= 3);  // the head, the eyes, the lower teeth and tongue the jaw carries
    QVERIFY(meshNamed(model_, "eyes") && !meshNamed(model_, "eyes")->primitives[0].targets.empty());
    QVERIFY(meshNamed(model_, "tongue") && !meshNamed(model_, "tongue")->primitives[0].targets.empty());
  }

  void weightsAreAtMostFourAndSumToOne() {
    for (const tinygltf::Mesh& m : model_.meshes) {
      const auto& p = m.primitives[0];
      QVERIFY(p.attributes.count("JOINTS_0") && p.attributes.count("WEIGHTS_0"));
      QVERIFY(!p.attributes.count("JOINTS_1"));
      const tinygltf::Accessor& w = model_.accessors[std::size_t(p.attributes.at("WEIGHTS_0"))];
      const tinygltf::BufferView& view = model_.bufferViews[std::size_t(w.bufferView)];
      const float* values = reinterpret_cast<const float*>(model_.buffers[0].data.data() + view.byteOffset + w.byteOffset);
      for (std::size_t v = 0; v < w.count; ++v) {
        const float sum = values[4 * v] + values[4 * v + 1] + values[4 * v + 2] + values[4 * v + 3];
        QVERIFY2(std::fabs(sum - 1.0f) < 1e-6f, qPrintable(QString::fromStdString(m.name) + QString(" vertex %1 sums to %2").arg(v).arg(sum)));
      }
    }
  }

  void aLeftSmileLiftsTheLeftMouthCornerAndJawOpenDropsTheChin() {
    const tinygltf::Mesh& head = *meshNamed(model_, "Head");
    const auto& primitive = head.primitives[0];
    const std::vector<glm::vec3> positions = readVec3(model_, primitive.attributes.at("POSITION"));
    const QStringList names = targetNames(head);
    const auto delta = [&](const QString& target, const std::string& landmark) {
      const glm::vec3 at = avatar_->findLandmark(landmark)->position;
      std::size_t nearest = 0;
      for (std::size_t v = 0; v < positions.size(); ++v)
        if (glm::distance(positions[v], at) < glm::distance(positions[nearest], at)) nearest = v;
      return readVec3(model_, primitive.targets[std::size_t(names.indexOf(target))].at("POSITION"))[nearest];
    };
    const glm::vec3 left = delta("mouthSmileLeft", "mouth_corner_left"), right = delta("mouthSmileLeft", "mouth_corner_right");
    QVERIFY2(left.y > 0.001f, qPrintable(QString("the left corner rose %1 m").arg(left.y)));
    QVERIFY2(glm::length(right) < 0.25f * glm::length(left), qPrintable(QString("the right corner moved %1 m").arg(glm::length(right))));
    // The right smile mirrors the left.
    const glm::vec3 mirrored = delta("mouthSmileRight", "mouth_corner_right");
    QVERIFY(std::fabs(mirrored.y - left.y) < 0.2f * left.y && mirrored.x < 0.0f && left.x > 0.0f);
    QVERIFY2(delta("jawOpen", "chin").y < -0.005f, "jawOpen lowers the chin by more than 5 mm");
    QVERIFY(delta("viseme_sil", "chin") == glm::vec3(0.0f));
    QVERIFY2(delta("viseme_aa", "chin").y < -0.002f, "viseme_aa opens the mouth");
  }

  void assimpReadsTheSameMeshesJointsAndTargets() {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(glb_.toStdString(), 0);
    QVERIFY2(scene, importer.GetErrorString());
    QCOMPARE(scene->mNumMeshes, unsigned(model_.meshes.size()));
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      const aiMesh* mesh = scene->mMeshes[m];
      const tinygltf::Mesh* ours = meshNamed(model_, mesh->mName.C_Str());
      QVERIFY2(ours, mesh->mName.C_Str());
      QCOMPARE(std::size_t(mesh->mNumVertices), model_.accessors[std::size_t(ours->primitives[0].attributes.at("POSITION"))].count);
      QCOMPARE(std::size_t(mesh->mNumAnimMeshes), ours->primitives[0].targets.size());
      QVERIFY(mesh->mNumBones > 0);
      if (mesh->mNumAnimMeshes) QCOMPARE(QString(mesh->mAnimMeshes[0]->mName.C_Str()), targetNames(*ours)[0]);
    }
  }

  // VRM 1.0: the same avatar bound in a T-pose, standing on y = 0, facing +z, read by
  // @pixiv/three-vrm with its humanoid bones, meta and expressions.
  void theVrmLoadsInThreeVrmWithItsHumanoidAndExpressions() {
    const QString vrm = dir_.filePath("sample.vrm");
    const auto run = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--out", vrm,
                                       "--author", "Avatara tests"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonObject report = test::validateGltf(vrm);
    QVERIFY2(!report.contains("failure") && report["errors"].toInt() == 0, QJsonDocument(report).toJson().constData());
    QVERIFY(report["info"].toObject()["extensionsUsed"].toArray().contains("VRMC_vrm"));

    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    QVERIFY2(loader.LoadBinaryFromFile(&model, &error, &warning, vrm.toStdString()), error.c_str());
    QVERIFY(model.extensions.count("VRMC_vrm"));
    QCOMPARE(model.meshes.size(), model_.meshes.size());
    QCOMPARE(targetNames(*meshNamed(model, "Head")), targetNames(*meshNamed(model_, "Head")));

    QTemporaryDir shots;
    const QJsonObject job{{"file", vrm}, {"vrm", true}, {"width", 320}, {"height", 320}, {"background", QJsonArray{1.0, 0.0, 1.0}},
                          {"camera", QJsonObject{{"eye", QJsonArray{0, 1.55, 0.7}}, {"target", QJsonArray{0, 1.55, 0}}, {"fov", 25},
                                                 {"near", 0.1}, {"far", 10}}},
                          {"shots", QJsonArray{QJsonObject{{"out", shots.filePath("neutral.png")}},
                                               QJsonObject{{"out", shots.filePath("aa.png")}, {"expressions", QJsonObject{{"aa", 1.0}}}}}}};
    const QJsonObject printed = test::renderInBrowser(shots.path(), job);
    QVERIFY2(!printed.contains("failure"), qPrintable(printed["failure"].toString()));
    const QJsonObject found = printed["vrm"].toObject();
    QCOMPARE(found["meta"].toObject()["version"].toString(), QString("1"));  // three-vrm read it as VRM 1.0
    QCOMPARE(found["meta"].toObject()["authors"].toArray().first().toString(), QString("Avatara tests"));
    QStringList bones;
    for (const QJsonValue& b : found["humanBones"].toArray()) bones << b.toString();
    for (const char* required : {"hips", "spine", "head", "leftUpperArm", "leftLowerArm", "leftHand", "rightUpperArm", "rightLowerArm",
                                 "rightHand", "leftUpperLeg", "leftLowerLeg", "leftFoot", "rightUpperLeg", "rightLowerLeg", "rightFoot",
                                 "neck", "chest", "leftEye", "rightEye", "leftIndexProximal", "rightThumbDistal"})
      QVERIFY2(bones.contains(required), required);
    QStringList expressions;
    for (const QJsonValue& e : found["expressions"].toArray()) expressions << e.toString();
    for (const char* preset : {"aa", "ih", "ou", "ee", "oh", "blink", "blinkLeft", "blinkRight", "happy", "angry", "sad", "relaxed", "surprised", "neutral"})
      QVERIFY2(expressions.contains(preset), preset);
    QVERIFY(expressions.contains("smile_open"));  // the knowledge base's others, as custom expressions
    // A T-pose: each hand straight out from its shoulder, the left at +x (facing +z); standing on 0.
    const QJsonObject at = found["bonePositions"].toObject();
    const auto y = [&](const char* bone) { return at[bone].toArray()[1].toDouble(); };
    const auto x = [&](const char* bone) { return at[bone].toArray()[0].toDouble(); };
    QVERIFY2(std::fabs(y("leftHand") - y("leftUpperArm")) < 0.03 && x("leftHand") > x("leftUpperArm") + 0.4,
             qPrintable(QString("the left hand at %1 %2, its upper arm at %3 %4").arg(x("leftHand")).arg(y("leftHand")).arg(x("leftUpperArm")).arg(y("leftUpperArm"))));
    QVERIFY(std::fabs(y("rightHand") - y("rightUpperArm")) < 0.03 && x("rightHand") < x("rightUpperArm") - 0.4);
    QVERIFY(x("leftEye") > 0.0 && x("rightEye") < 0.0);
    QVERIFY2(std::fabs(found["box"].toObject()["min"].toArray()[1].toDouble()) < 0.002, "the soles rest on y = 0");
    // The aa preset opens the mouth in three-vrm's picture.
    const QImage neutral(shots.filePath("neutral.png")), aa(shots.filePath("aa.png"));
    QVERIFY(!neutral.isNull() && neutral.size() == aa.size());
    int changed = 0;
    for (int py = 0; py < neutral.height(); ++py)
      for (int px = 0; px < neutral.width(); ++px) changed += std::abs(qGray(neutral.pixel(px, py)) - qGray(aa.pixel(px, py))) > 24;
    QVERIFY2(changed > 200, qPrintable(QString("aa changed %1 pixels").arg(changed)));
  }

  // `--text`: the sentence as the file's animation, its speech and timings beside it.
  void aSentenceComesWithItsSpeechAndTimings() {
    const QString glb = dir_.filePath("hello.glb");
    const auto run = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--out", glb,
                                       "--text", "Hello, Bob!", "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonObject animation = QJsonDocument::fromJson(run.out).object()["animation"].toObject();
    QVERIFY(animation["frames"].toInt() > 20);
    QVERIFY2(animation["faceErrorMillimetres"].toObject()["max"].toDouble() < 3.0, run.out.constData());
    QFile wav(dir_.filePath("hello.wav")), timings(dir_.filePath("hello.json"));
    QVERIFY(wav.exists() && timings.open(QIODevice::ReadOnly));
    const QJsonObject head = QJsonDocument::fromJson(timings.readAll()).object();
    QCOMPARE(head["audio"].toString(), QString("hello.wav"));
    QCOMPARE(head["words"].toArray(), (QJsonArray{"Hello", "Bob"}));
    QVERIFY(head["visemes"].toArray().contains(QJsonValue("PP")));  // the b of Bob closes the lips
    // The sound lasts as the animation does, give or take its silent tail.
    const double seconds = double(wav.size() - 44) / (2.0 * 22050.0);
    QVERIFY2(std::fabs(seconds - animation["duration"].toDouble()) < 0.6,
             qPrintable(QString("speech %1 s, animation %2 s").arg(seconds).arg(animation["duration"].toDouble())));
  }

  void badRequestsAreRefusedAndLeaveNoFile() {
    // A VRM holds no animation; a licence is for a VRM.
    auto refused = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--out",
                                     dir_.filePath("talk.vrm"), "--text", "Hello"});
    QCOMPARE(refused.code, 2);
    QVERIFY2(refused.err.contains("VRM") && !QFileInfo::exists(dir_.filePath("talk.vrm")), refused.err.constData());
    refused = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--out", dir_.filePath("a.glb"),
                                "--licence", "https://example.com"});
    QCOMPARE(refused.code, 2);
    QVERIFY(!QFileInfo::exists(dir_.filePath("a.glb")));
    // An unknown format is a usage error.
    auto run = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--out", dir_.filePath("a.fbx")});
    QCOMPARE(run.code, 2);
    QVERIFY(run.err.contains("a.fbx"));
    // A folder that does not exist: the error names the target; nothing is left.
    const QString missing = dir_.filePath("no/such/folder/a.glb");
    run = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--out", missing});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("no/such/folder"), run.err.constData());
    QVERIFY(!QFileInfo::exists(missing));
    // An avatar without a skeleton has nothing to skin.
    const QString bare = dir_.filePath("bare.xml");
    QFile file(bare);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"(<avatar name="bare" version="1" units="metre"><part name="body" kind="body">
                   <mesh id="skin" src="Collada/human.zae" object="human-base"/></part></avatar>)");
    file.close();
    run = test::runAvatara({"export", "--avatar", bare, "--out", dir_.filePath("bare.glb")});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("bare.xml") && run.err.contains("skeleton"), run.err.constData());
    QVERIFY(!QFileInfo::exists(dir_.filePath("bare.glb")));
  }
};

QTEST_GUILESS_MAIN(TestExport)
#include "test_export.moc"
