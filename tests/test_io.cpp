// runtime/io: which importer reads a file and which exporter writes one is decided by the
// extension in any letter case; a file nobody handles, or a subject without what an exporter
// needs, is refused naming the file; what the exporters write reads back as what was exported.
#include <QtTest>

#include <fstream>

#include "fixtures/sample_files.h"
#include "plugins/assimp/assimp_clip_importer.h"
#include "runtime/body/bvh.h"
#include "runtime/io/exporter.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/pipeline/schedule.h"

using namespace avatara;

class TestIo : public QObject {
  Q_OBJECT

 private slots:
  void importersAreChosenByExtensionInAnyCase() {
    const io::ClipImporters builtIn;
    QCOMPARE(builtIn.forFile("walk.bvh")->name(), std::string("bvh"));
    QCOMPARE(builtIn.forFile("WALK.BVH")->name(), std::string("bvh"));
    QVERIFY(!builtIn.forFile("walk.fbx"));
    const io::ClipImporters withAssimp = plugins::clipImporters();
    QCOMPARE(withAssimp.forFile("Walk.Bvh")->name(), std::string("bvh"));  // ours first
    QCOMPARE(withAssimp.forFile("dance.FBX")->name(), std::string("assimp"));
    auto unknown = withAssimp.read("moves.xyz");
    QVERIFY(!unknown.ok());
    QCOMPARE(unknown.error().message, std::string("moves.xyz: no importer reads '.xyz' files (registered: bvh, assimp)"));
  }

  void anUpperCaseCaptureImportsAsTheLowerCaseOne() {
    QTemporaryDir dir;
    const std::filesystem::path upper = dir.filePath("WALK.BVH").toStdString();
    std::filesystem::copy_file(test::dataFile("BVH/01_01.bvh"), upper);
    auto a = plugins::clipImporters().read(upper);
    auto b = plugins::clipImporters().read(test::dataFile("BVH/01_01.bvh"));
    QVERIFY(a.ok() && b.ok());
    QCOMPARE(a->clip.frameCount(), b->clip.frameCount());
    QCOMPARE(a->skeleton.size(), b->skeleton.size());
  }

  void exportersWriteWhatTheyAreGivenAndRefuseWhatTheyLack() {
    QTemporaryDir dir;
    const io::Exporters exporters;
    pipeline::Schedule schedule;
    schedule.duration = 1.0;
    schedule.words = {{"hi", 0.1, 0.6}};
    schedule.gestures = {pipeline::gestureStrokingAt("greeting", 0.1, 0.5f)};
    const io::ExportSubject performance{.schedule = &schedule, .language = "en", .sampleRate = 22050};
    // The control protocol, read back.
    const std::string xml = dir.filePath("s.XML").toStdString();
    QVERIFY(exporters.write(performance, xml).ok());
    auto back = pipeline::loadControlProtocol(xml);
    QVERIFY(back.ok());
    QCOMPARE(back->words[0].end, 0.6);
    // The JSON, parsed.
    const std::string json = dir.filePath("s.json").toStdString();
    QVERIFY(exporters.write(performance, json).ok());
    QFile file(QString::fromStdString(json));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
    QCOMPARE(root["words"].toArray()[0].toObject()["text"].toString(), QString("hi"));
    QCOMPARE(root["gestures"].toArray()[0].toObject()["function"].toString(), QString("greeting"));
    QCOMPARE(root["sampleRate"].toInt(), 22050);
    // A motion, read back by our BVH reader.
    const body::Skeleton& skeleton = test::sampleBiped();
    body::Clip clip;
    clip.jointCount = skeleton.size();
    clip.frameTime = 1.0f / 30.0f;
    for (int f = 0; f < 3; ++f)
      for (const auto& pose : body::restPose(skeleton)) clip.poses.push_back(pose);
    const std::string bvh = dir.filePath("m.bvh").toStdString();
    QVERIFY(exporters.write({.skeleton = &skeleton, .clip = &clip}, bvh).ok());
    auto motion = body::readBvh(bvh);
    QVERIFY2(motion.ok(), motion.ok() ? "" : motion.error().message.c_str());
    QCOMPARE(motion->frameCount, std::size_t(3));
    // What an exporter lacks, and what nobody writes, are refused naming the file; nothing is left.
    const std::string obj = dir.filePath("a.obj").toStdString();
    auto lacking = exporters.write(performance, obj);
    QVERIFY(!lacking.ok());
    QCOMPARE(lacking.error().message, obj + ": the obj exporter needs a posed avatar");
    QVERIFY(!std::filesystem::exists(obj));
    auto unknown = exporters.write(performance, dir.filePath("s.fbx").toStdString());
    QVERIFY(!unknown.ok());
    QVERIFY2(unknown.error().message.find("registered: obj, bvh, control-protocol, schedule-json") != std::string::npos,
             unknown.error().message.c_str());
  }
};

QTEST_APPLESS_MAIN(TestIo)
#include "test_io.moc"
