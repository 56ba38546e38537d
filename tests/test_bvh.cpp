// Our BVH parser against assimp's importer (an independent implementation) on the CMU files
// of assimp-testmodels: same joints, same frames, same world positions of every joint. Then
// round trips, resampling, and broken files that must fail on the right line.
#include <QtTest>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <map>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <glm/geometric.hpp>

#include "plugins/assimp/assimp_clip_importer.h"
#include "runtime/body/bvh.h"
#include "test_support.h"

using namespace avatara;
using avatara::test::dataFile;
namespace fs = std::filesystem;

namespace {

// World positions of assimp's nodes at a frame, by node name.
std::map<std::string, glm::vec3> assimpWorld(const aiScene& scene, unsigned frame) {
  std::map<std::string, const aiNodeAnim*> channels;
  const aiAnimation& anim = *scene.mAnimations[0];
  for (unsigned c = 0; c < anim.mNumChannels; ++c) channels[anim.mChannels[c]->mNodeName.C_Str()] = anim.mChannels[c];
  std::map<std::string, glm::vec3> out;
  std::function<void(const aiNode&, const aiMatrix4x4&)> walk = [&](const aiNode& node, const aiMatrix4x4& parent) {
    aiMatrix4x4 local = node.mTransformation;
    if (auto it = channels.find(node.mName.C_Str()); it != channels.end()) {
      const aiNodeAnim& ch = *it->second;
      const aiQuaternion q = ch.mRotationKeys[std::min(frame, ch.mNumRotationKeys - 1)].mValue;
      const aiVector3D p = ch.mPositionKeys[std::min(frame, ch.mNumPositionKeys - 1)].mValue;
      local = aiMatrix4x4(aiVector3D(1, 1, 1), q, p);
    }
    const aiMatrix4x4 world = parent * local;
    out[node.mName.C_Str()] = glm::vec3(world.a4, world.b4, world.c4);
    for (unsigned c = 0; c < node.mNumChildren; ++c) walk(*node.mChildren[c], world);
  };
  walk(*scene.mRootNode, aiMatrix4x4());
  return out;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

class TestBvh : public QObject {
  Q_OBJECT
 private slots:
  void agreesWithAssimp_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("joints");
    QTest::addColumn<int>("frames");
    QTest::newRow("01_01") << "BVH/01_01.bvh" << 31 << 2752;
    QTest::newRow("01_03") << "BVH/01_03.bvh" << 31 << -1;
    QTest::newRow("Boxing_Toes") << "BVH/Boxing_Toes.bvh" << 21 << -1;
  }

  void agreesWithAssimp() {
    QFETCH(QString, file);
    QFETCH(int, joints);
    QFETCH(int, frames);
    const fs::path path = dataFile(file.toStdString());
    auto motion = body::readBvh(path);
    QVERIFY2(motion.ok(), motion.ok() ? "" : motion.error().message.c_str());

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), 0);
    QVERIFY2(scene && scene->mNumAnimations == 1, importer.GetErrorString());
    const aiAnimation& anim = *scene->mAnimations[0];

    int realJoints = 0;
    for (const auto& j : motion->skeleton.joints) realJoints += !j.endSite;
    QCOMPARE(realJoints, joints);
    QCOMPARE(int(anim.mNumChannels), joints);
    if (frames > 0) QCOMPARE(int(motion->frameCount), frames);
    QCOMPARE(motion->frameCount, std::size_t(anim.mChannels[0]->mNumRotationKeys));

    const body::Clip clip = motion->toClip();
    std::vector<glm::mat4> model(motion->skeleton.size());
    float worst = 0.0f, scale = 0.0f;
    for (std::size_t f = 0; f < motion->frameCount; f += std::max<std::size_t>(1, motion->frameCount / 25)) {
      body::localToModel(motion->skeleton, clip.frame(f), model);
      const auto theirs = assimpWorld(*scene, unsigned(f));
      for (std::size_t j = 0; j < motion->skeleton.size(); ++j) {
        if (motion->skeleton.joints[j].endSite) continue;
        auto it = theirs.find(motion->skeleton.joints[j].name);
        QVERIFY2(it != theirs.end(), motion->skeleton.joints[j].name.c_str());
        const glm::vec3 ours(model[j][3]);
        worst = std::max(worst, glm::length(ours - it->second));
        scale = std::max(scale, glm::length(it->second));
      }
    }
    qInfo("%s: %zu frames, largest joint position difference %.2e of a %.1f-unit figure", qPrintable(file),
          motion->frameCount, double(worst), double(scale));
    QVERIFY(worst < 1e-4f * scale);
  }

  void frameTimeAndDuration() {
    auto motion = body::readBvh(dataFile("BVH/01_01.bvh"));
    QVERIFY(motion.ok());
    QVERIFY(std::abs(motion->frameTime - 1.0f / 120.0f) < 1e-6f);
    auto boxing = body::readBvh(dataFile("BVH/Boxing_Toes.bvh"));
    QVERIFY(boxing.ok());
    QVERIFY(std::abs(boxing->frameTime - 0.01f) < 1e-6f);
    const body::Clip clip = motion->toClip();
    QVERIFY(std::abs(clip.duration() - 2751.0f / 120.0f) < 1e-3f);
  }

  void writeThenReadIsExact() {
    auto motion = body::readBvh(dataFile("BVH/Boxing_Toes.bvh"));
    QVERIFY(motion.ok());
    auto again = body::parseBvh(body::formatBvh(*motion), "written");
    QVERIFY2(again.ok(), again.ok() ? "" : again.error().message.c_str());
    QCOMPARE(again->frameCount, motion->frameCount);
    QCOMPARE(again->frameTime, motion->frameTime);
    QVERIFY(again->values == motion->values);
    QCOMPARE(again->skeleton.size(), motion->skeleton.size());
    for (std::size_t j = 0; j < motion->skeleton.size(); ++j) {
      QCOMPARE(again->skeleton.joints[j].name, motion->skeleton.joints[j].name);
      QCOMPARE(again->skeleton.joints[j].parent, motion->skeleton.joints[j].parent);
      QCOMPARE(again->skeleton.joints[j].offset, motion->skeleton.joints[j].offset);
      QVERIFY(again->channels[j] == motion->channels[j]);
    }
  }

  void clipToBvhKeepsTheMotion() {
    // A clip written in our own channel layout (Z-X-Y) and read back poses the same joints.
    auto motion = body::readBvh(dataFile("BVH/01_01.bvh"));
    QVERIFY(motion.ok());
    const body::Clip clip = motion->toClip();
    auto again = body::parseBvh(body::formatBvh(body::toBvh(motion->skeleton, clip)), "converted");
    QVERIFY(again.ok());
    const body::Clip back = again->toClip();
    std::vector<glm::mat4> a(motion->skeleton.size()), b(motion->skeleton.size());
    for (std::size_t f : {std::size_t(0), std::size_t(700), std::size_t(2751)}) {
      body::localToModel(motion->skeleton, clip.frame(f), a);
      body::localToModel(again->skeleton, back.frame(f), b);
      for (std::size_t j = 0; j < a.size(); ++j) QVERIFY(glm::length(glm::vec3(a[j][3]) - glm::vec3(b[j][3])) < 1e-3f);
    }
  }

  void resampling() {
    auto motion = body::readBvh(dataFile("BVH/01_01.bvh"));
    QVERIFY(motion.ok());
    const body::Clip clip = motion->toClip();
    const body::Clip at30 = clip.resampled(30.0f);
    QCOMPARE(at30.frameCount(), std::size_t(2751 / 4 + 1));
    // Frame 10 at 30 Hz is frame 40 at 120 Hz.
    for (std::size_t j = 0; j < clip.jointCount; ++j) {
      QVERIFY(glm::length(at30.frame(10)[j].translation - clip.frame(40)[j].translation) < 1e-4f);
      QVERIFY(std::abs(glm::dot(at30.frame(10)[j].rotation, clip.frame(40)[j].rotation)) > 0.99999f);
    }
    // Halfway between two frames the root is halfway between them.
    std::vector<body::JointPose> pose(clip.jointCount);
    clip.sample(100.5f / 120.0f, pose);
    const glm::vec3 mid = 0.5f * (clip.frame(100)[0].translation + clip.frame(101)[0].translation);
    QVERIFY(glm::length(pose[0].translation - mid) < 1e-4f);
  }

  void crlfAndTabs() {
    std::string text = readText(dataFile("BVH/Boxing_Toes.bvh"));
    std::string crlf;
    for (char c : text) {
      if (c == '\n') crlf += "\r\n";
      else crlf += c == ' ' ? '\t' : c;
    }
    auto a = body::parseBvh(text, "lf"), b = body::parseBvh(crlf, "crlf");
    QVERIFY(a.ok() && b.ok());
    QVERIFY(a->values == b->values);
  }

  // Channel values are read by a fast path for plain decimals and by from_chars otherwise;
  // every value must come out as from_chars reads it, to the bit, whatever its form.
  void valuesReadAsFromCharsDoes() {
    std::string motion = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
                         " End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\n";
    std::vector<std::string> words;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> magnitude(-7.0, 5.99);
    const char* formats[] = {"%.6f", "%.2f", "%.0f", "%.9f", "%.12f", "%g", "%e", "%.8f", "%+.4f", "%.10f"};
    for (int i = 0; i < 30000; ++i) {
      const double value = (random() % 2 ? -1.0 : 1.0) * std::pow(10.0, magnitude(random));
      char text[64];
      std::snprintf(text, sizeof text, formats[i % std::size(formats)], value);
      words.emplace_back(text);
    }
    // Around the fast path's bounds: 2^24 in the digits, ten after the point.
    for (const char* edge : {"0", "-0", "+0.0", "1677.7216", "1677.7217", "-167772.16", "0.0000000001", "0.00000000001",
                             "1.", ".5", "-.25", "123456.7890", "99999.999", "838860.85", "1000000"})
      words.emplace_back(edge);
    while (words.size() % 3) words.emplace_back("1");
    motion += "Frames: " + std::to_string(words.size() / 3) + "\nFrame Time: 0.01\n";
    for (std::size_t i = 0; i < words.size(); ++i) motion += words[i] + (i % 3 == 2 ? "\n" : " ");
    auto parsed = body::parseBvh(motion, "values.bvh");
    QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().message.c_str());
    QCOMPARE(parsed->values.size(), words.size());
    for (std::size_t i = 0; i < words.size(); ++i) {
      std::string_view word = words[i];
      if (word.size() > 1 && word[0] == '+') word.remove_prefix(1);
      float expected = 0.0f;
      std::from_chars(word.data(), word.data() + word.size(), expected);
      QVERIFY2(std::memcmp(&expected, &parsed->values[i], sizeof(float)) == 0,
               qPrintable(QString("'%1' read as %2, from_chars gives %3")
                              .arg(QString::fromStdString(words[i])).arg(double(parsed->values[i]), 0, 'g', 12).arg(double(expected), 0, 'g', 12)));
    }
  }

  void badFiles_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("expected");
    const QString head = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                         " JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 5 0\n  }\n }\n}\n";
    const QString motion = "MOTION\nFrames: 2\nFrame Time: 0.0333333\n";
    const QString good = "0 90 0 0 0 0 10 20 30\n1 90 0 0 0 0 11 21 31\n";
    QTest::newRow("truncated frames") << head + motion + "0 90 0 0 0 0 10 20 30\n" << 20 << "ends after 1 of 2 frames";
    QTest::newRow("too few values") << head + motion + "0 90 0 0 0 0 10 20\n1 90 0 0 0 0 11 21 31\n" << 19 << "frame 1 has 8 values";
    QTest::newRow("too many values") << head + motion + "0 90 0 0 0 0 10 20 30 40\n1 90 0 0 0 0 11 21 31\n" << 19 << "more than 9 values";
    QTest::newRow("not a number") << head + motion + "0 90 0 0 x 0 10 20 30\n" + "1 90 0 0 0 0 11 21 31\n" << 19 << "got 'x'";
    QTest::newRow("not finite") << head + motion + "0 90 0 0 0 0 10 20 30\n1 90 0 0 nan 0 11 21 31\n" << 20 << "got 'nan'";
    QTest::newRow("absurd channel count") << QString(head).replace("CHANNELS 3", "CHANNELS 3000") + motion + good << 9 << "0 to 6 channels";
    QTest::newRow("unknown channel") << QString(head).replace("Zrotation Xrotation Yrotation\n  End", "Zrotation Xrotation Wrotation\n  End") + motion + good
                                     << 9 << "got 'Wrotation'";
    QTest::newRow("duplicate joint") << QString(head).replace("JOINT Spine", "JOINT Hips") + motion + good << 6 << "'Hips' is used twice";
    QTest::newRow("absurd frame count") << head + "MOTION\nFrames: 99999999999\nFrame Time: 0.03\n" + good << 17 << "whole number";
    QTest::newRow("missing brace") << QString(head).replace(" {\n  OFFSET 0 10 0", "  OFFSET 0 10 0") + motion + good << 7 << "expected '{'";
    QTest::newRow("no hierarchy") << QString("ROOT Hips\n") << 1 << "expected HIERARCHY";
    QTest::newRow("garbage") << QString("x\ny\n") << 1 << "expected HIERARCHY";
    QTest::newRow("empty") << QString("") << 1 << "expected HIERARCHY";
    QString deep = "HIERARCHY\nROOT J0\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n";
    for (int i = 1; i < 200; ++i) deep += QString("JOINT J%1\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n").arg(i);
    QTest::newRow("deep nesting") << deep << 6 + 127 * 4 << "nested deeper than 128";
  }

  void badFiles() {
    QFETCH(QString, text);
    QFETCH(int, line);
    QFETCH(QString, expected);
    auto motion = body::parseBvh(text.toStdString(), "bad.bvh");
    QVERIFY(!motion.ok());
    const std::string& message = motion.error().message;
    QVERIFY2(message.rfind("bad.bvh:" + std::to_string(line) + ": ", 0) == 0, message.c_str());
    QVERIFY2(message.find(expected.toStdString()) != std::string::npos, message.c_str());
  }

  void assimpClipImporterAgreesWithTheParser() {
    // The same capture through assimp's importer into our clip type, and through our parser.
    auto imported = plugins::readClip(dataFile("BVH/Boxing_Toes.bvh"));
    QVERIFY2(imported.ok(), imported.ok() ? "" : imported.error().message.c_str());
    auto motion = body::readBvh(dataFile("BVH/Boxing_Toes.bvh"));
    QVERIFY(motion.ok());
    const body::Clip ours = motion->toClip();
    QCOMPARE(imported->clip.frameCount(), ours.frameCount());
    QVERIFY(std::abs(imported->clip.frameTime - ours.frameTime) < 1e-6f);
    std::vector<glm::mat4> a(motion->skeleton.size()), b(imported->skeleton.size());
    for (std::size_t f : {std::size_t(0), std::size_t(1000), ours.frameCount() - 1}) {
      body::localToModel(motion->skeleton, ours.frame(f), a);
      body::localToModel(imported->skeleton, imported->clip.frame(f), b);
      for (std::size_t j = 0; j < motion->skeleton.size(); ++j) {
        if (motion->skeleton.joints[j].endSite) continue;
        const auto k = imported->skeleton.find(motion->skeleton.joints[j].name);
        QVERIFY2(k, motion->skeleton.joints[j].name.c_str());
        QVERIFY(glm::length(glm::vec3(a[j][3]) - glm::vec3(b[*k][3])) < 1e-3f);
      }
    }
  }

  void fbxClip() {
    auto imported = plugins::readClip(dataFile("FBX/animation_with_skeleton.fbx"));
    QVERIFY2(imported.ok(), imported.ok() ? "" : imported.error().message.c_str());
    QVERIFY(imported->skeleton.size() >= 2);
    QVERIFY(imported->clip.frameCount() >= 2);
    QCOMPARE(imported->clip.jointCount, imported->skeleton.size());
    // A mesh with no animation is an error, not an empty clip.
    auto still = plugins::readClip(dataFile("Collada/human.zae"));
    QVERIFY(!still.ok());
    QVERIFY(still.error().message.find("holds no animation") != std::string::npos);
  }

  void goodSmallFile() {
    const std::string text =
        "HIERARCHY\r\nROOT Hips\r\n{\r\n\tOFFSET 0 0 0\r\n\tCHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\r\n"
        "\tEnd Site\r\n\t{\r\n\t\tOFFSET 0 1 0\r\n\t}\r\n}\r\nMOTION\r\nFrames: 1\r\nFrame Time: 0.5\r\n1 2 3 90 0 0\r\n";
    auto motion = body::parseBvh(text, "small");
    QVERIFY2(motion.ok(), motion.ok() ? "" : motion.error().message.c_str());
    const body::Clip clip = motion->toClip();
    std::vector<glm::mat4> model(2);
    body::localToModel(motion->skeleton, clip.frame(0), model);
    QVERIFY(glm::length(glm::vec3(model[0][3]) - glm::vec3(1, 2, 3)) < 1e-6f);
    // 90° about Y leaves the +Y end site where it is.
    QVERIFY(glm::length(glm::vec3(model[1][3]) - glm::vec3(1, 3, 3)) < 1e-6f);
  }
};

QTEST_APPLESS_MAIN(TestBvh)
#include "test_bvh.moc"
