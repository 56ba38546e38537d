// The avatara command as a user meets it: exit codes, one-line errors naming the file and the
// problem, JSON a program can read, and no half-written pictures.
#include <QtTest>

#include <cmath>

#include "cli_support.h"
#include "media_support.h"
#include "test_support.h"

using avatara::DataSearchPath;

namespace {

using avatara::test::Run;
using avatara::test::runAvatara;

QString sample() { return QString::fromStdString(avatara::test::sampleAvatarPath()); }

// Errors are one line (Qt's own start-up chatter aside) that names the culprit.
void expectOneLineError(const Run& run, int code, const QString& mentions) {
  QCOMPARE(run.code, code);
  QByteArray ours;
  for (const QByteArray& line : run.err.split('\n'))
    if (line.startsWith("avatara")) ours += line + '\n';
  QCOMPARE(ours.count('\n'), 1);
  QVERIFY2(ours.contains(mentions.toUtf8()), ours.constData());
}

}  // namespace

class TestCli : public QObject {
  Q_OBJECT
 private slots:
  void helpAndUsage() {
    QCOMPARE(runAvatara({"--help"}).code, 0);
    QCOMPARE(runAvatara({}).code, 2);
    QCOMPARE(runAvatara({"info", "--help"}).code, 0);
    QVERIFY(runAvatara({"render", "--help"}).out.contains("--view"));
    expectOneLineError(runAvatara({"dance"}), 2, "unknown command 'dance'");
    expectOneLineError(runAvatara({"info", "--avatar", sample(), "--colour"}), 2, "unknown flag '--colour'");
    expectOneLineError(runAvatara({"info"}), 2, "--avatar FILE is required");
    expectOneLineError(runAvatara({"render", "--avatar", sample(), "--size", "big", "--out", "x.png"}), 2, "--size");
    expectOneLineError(runAvatara({"render", "--avatar", sample(), "--view", "feet", "--out", "x.png"}), 2, "--view");
  }

  void infoJson() {
    const Run run = runAvatara({"info", "--avatar", sample(), "--json"});
    QCOMPARE(run.code, 0);
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(run.out, &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    const QJsonObject root = doc.object();
    QCOMPARE(root["units"].toString(), QString("metre"));
    QVERIFY(root["vertices"].toInt() > 13380 + 1064);  // skin, eyes and the mouth's accessories
    QCOMPARE(root["parts"].toArray().size(), 5);  // body, head, hair, scarf, mouth
    QJsonObject skin;
    for (const auto part : root["parts"].toArray())
      for (const auto mesh : part.toObject()["meshes"].toArray())
        if (mesh.toObject()["id"].toString() == "skin") skin = mesh.toObject();
    QCOMPARE(skin["vertices"].toInt(), 13380);
    QCOMPARE(skin["sourceFaces"].toInt(), 13378);
    QVERIFY(root["landmarks"].toArray().size() >= 4);
    const QJsonArray size = root["bounds"].toObject()["size"].toArray();
    QVERIFY(size[1].toDouble() > 1.65 && size[1].toDouble() < 1.68);  // 1.66 m, and the hair on the crown
    // What deforms each part: the head's muscle face, the body's skin, the hair's springs.
    std::map<QString, QJsonObject> deformers;
    for (const auto part : root["parts"].toArray())
      for (const auto d : part.toObject()["deformers"].toArray()) deformers[part.toObject()["name"].toString() + "/" + d.toObject()["kind"].toString()] = d.toObject();
    QVERIFY(deformers.count("head/muscles") && deformers.count("body/skin") && deformers.count("hair/mass-spring") &&
            deformers.count("scarf/mass-spring"));
    QVERIFY(deformers["hair/mass-spring"]["static"].toInt() > 0);
    QVERIFY(deformers["scarf/mass-spring"]["static"].toInt() > 0);
    QVERIFY(deformers["head/muscles"]["channels"].toInt() >= 30);
    QCOMPARE(deformers["body/skin"]["joints"].toInt(), 65);
    // Floats as the floats they are: 0.5258, not 0.5257999897.
    QVERIFY2(!run.out.contains("99999") && !run.out.contains("00000001"), run.out.left(400).constData());
  }

  void infoText() {
    const Run run = runAvatara({"info", "--avatar", sample()});
    QCOMPARE(run.code, 0);
    QVERIFY(run.out.contains("13380 vertices"));
    QVERIFY(run.out.contains("landmark nose_tip"));
    QVERIFY(run.out.contains("muscles  ") && run.out.contains("material   skin"));
  }

  void badInputs() {
    QTemporaryDir dir;
    expectOneLineError(runAvatara({"info", "--avatar", dir.filePath("none.xml")}), 1, dir.filePath("none.xml"));

    QFile bad(dir.filePath("bad.xml"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("<avatar>\n  <part name=\"body\" kind=\"body\">\n</avatar>\n");
    bad.close();
    expectOneLineError(runAvatara({"info", "--avatar", bad.fileName()}), 1, bad.fileName() + ":3:");

    // A mesh file that is not what its name says.
    QFile corrupt(dir.filePath("corrupt.zae"));
    QVERIFY(corrupt.open(QIODevice::WriteOnly));
    corrupt.write(QByteArray(5000, 'x'));
    corrupt.close();
    QFile desc(dir.filePath("corrupt.xml"));
    QVERIFY(desc.open(QIODevice::WriteOnly));
    desc.write("<avatar>\n  <part name=\"body\" kind=\"body\">\n    <mesh id=\"skin\" src=\"corrupt.zae\"/>\n  </part>\n</avatar>\n");
    desc.close();
    expectOneLineError(runAvatara({"info", "--avatar", desc.fileName()}), 1, desc.fileName() + ":3:");
    expectOneLineError(runAvatara({"render", "--avatar", desc.fileName(), "--out", dir.filePath("c.png")}), 1, "corrupt.zae");
    QVERIFY(!QFile::exists(dir.filePath("c.png")));
  }

  void renderWritesAPng() {
    QTemporaryDir dir;
    const QString out = dir.filePath("face.png");
    const Run run = runAvatara({"render", "--avatar", sample(), "--view", "face", "--size", "320x240", "--out", out});
    QVERIFY2(run.code == 0, run.err.constData());
    const QImage face(out);
    QCOMPARE(face.size(), QSize(320, 240));
    // The face fills the middle, lit warm; the corners are the background.
    const QColor middle = face.pixelColor(160, 120), corner = face.pixelColor(2, 2);
    QVERIFY2(middle.red() > corner.red() + 60 && middle.red() > middle.blue() + 30,
             qPrintable(QString("middle %1, corner %2").arg(middle.name(), corner.name())));
  }

  // A far avatar is drawn coarser: --lod auto picks by its height on screen and says which;
  // a bad level is refused before anything is loaded; --levels draws them all on one sheet.
  void levelsOfDetail() {
    QTemporaryDir dir;
    expectOneLineError(runAvatara({"render", "--avatar", sample(), "--lod", "7", "--out", dir.filePath("x.png")}), 2, "--lod must be auto or a level 0..3");
    expectOneLineError(runAvatara({"render", "--avatar", sample(), "--lod", "1", "--levels", "--out", dir.filePath("x.png")}), 2, "--levels");
    const QString far = dir.filePath("far.png");
    Run run = runAvatara({"render", "--avatar", sample(), "--view", "body", "--size", "240x320", "--lod", "auto", "--out", far});
    QVERIFY2(run.code == 0, run.err.constData());
    QVERIFY2(run.err.contains(": level 3") && run.err.contains("level of detail 3:"), run.err.constData());
    QCOMPARE(QImage(far).size(), QSize(240, 320));
    run = runAvatara({"render", "--avatar", sample(), "--view", "face", "--size", "240x320", "--lod", "auto", "--out", far});
    QVERIFY2(run.code == 0 && run.err.contains(": level 0"), run.err.constData());
    const QString sheet = dir.filePath("lod.png");
    run = runAvatara({"render", "--avatar", sample(), "--levels", "--size", "100x120", "--out", sheet});
    QVERIFY2(run.code == 0, run.err.constData());
    const QImage levels(sheet);
    QVERIFY(levels.width() >= 4 * 100 && levels.height() >= 2 * 120);
  }

  // Without a display a command that draws starts its own Xvfb; without Xvfb either it says so
  // in one line and exits 1 (before, Qt aborted it with exit 134).
  void drawingNeedsNoDisplay() {
    QTemporaryDir dir_;
    const QString png = dir_.filePath("no-display.png");
    QProcessEnvironment headless = QProcessEnvironment::systemEnvironment();
    headless.remove("DISPLAY");
    headless.remove("QT_QPA_PLATFORM");
    auto run = runAvatara({"render", "--avatar", sample(), "--out", png, "--size", "64x64"}, &headless);
    QVERIFY2(run.code == 0, run.err.constData());
    QVERIFY(QFileInfo(png).size() > 0);
    headless.insert("PATH", "/nonexistent");
    run = runAvatara({"face", "--avatar", sample(), "--expression", "happiness", "--out", dir_.filePath("no-xvfb.png")}, &headless);
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("no display") && run.err.count('\n') == 1, run.err.constData());
    // A video container is chosen by the name, or the name is refused.
    run = runAvatara({"say", "--avatar", sample(), "--text", "hi", "--out", dir_.filePath("x.avi")});
    QCOMPARE(run.code, 2);
    QVERIFY2(run.err.contains(".mp4, .mov or .mkv"), run.err.constData());
  }

  void faceListsItsKnowledgeAndSuggestsNames() {
    auto run = runAvatara({"face", "--avatar", sample(), "--list", "expressions"});
    QCOMPARE(run.code, 0);
    QVERIFY(run.out.count('\n') >= 60 && run.out.contains("happiness"));
    run = runAvatara({"face", "--avatar", sample(), "--list", "visemes", "--json"});
    QCOMPARE(run.code, 0);
    QCOMPARE(QJsonDocument::fromJson(run.out).array().size(), 20);
    run = runAvatara({"face", "--avatar", sample(), "--expression", "happy", "--json"});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("did you mean") && run.err.contains("happiness"), run.err.constData());
  }

  void faceJsonMeasuresASmile() {
    const Run run = runAvatara({"face", "--avatar", sample(), "--expression", "joy", "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonObject root = QJsonDocument::fromJson(run.out).object();
    const QJsonArray left = root["mouthCornerLeft"].toArray(), right = root["mouthCornerRight"].toArray();
    QVERIFY(left[1].toDouble() > 0.002 && right[1].toDouble() > 0.002);  // both corners rise
    QVERIFY(left[0].toDouble() > 0.0 && right[0].toDouble() < 0.0);      // and move apart
    QVERIFY(root["lipGap"].toDouble() > root["restLipGap"].toDouble());   // joy parts the lips
    bool lips = false;
    for (const auto r : root["regions"].toArray())
      if (r.toObject()["region"].toString() == "lips") lips = r.toObject()["maxDisplacement"].toDouble() > 0.002;
    QVERIFY(lips);
  }

  // say --metrics measures every frame of the sample script without rendering: the eyes stay in
  // their sockets (within 0.5 mm of where the head carries them), the eyes move, blinks last
  // 100-400 ms; --still and --no-blinks leave the eyes and lids to the script.
  void sayMetricsMeasureEveryFrame() {
    QTemporaryDir dir;
    const QString script = QFileInfo(sample()).dir().filePath("../../scripts/welcome.xml");
    const QString metrics = dir.filePath("welcome.json");
    Run run = runAvatara({"say", "--avatar", sample(), "--script", script, "--metrics", metrics});
    QVERIFY2(run.code == 0, run.err.constData());
    QFile file(metrics);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
    const QJsonArray frames = root["frames"].toArray();
    QVERIFY(frames.size() > 150);
    QCOMPARE(root["summary"].toObject()["frames"].toInt(), frames.size());
    double yawLow = 1, yawHigh = -1;
    for (const auto f : frames) {
      const QJsonObject m = f.toObject();
      QVERIFY(m["eyeballOffsetLeft"].toDouble(1) < 0.0005 && m["eyeballOffsetRight"].toDouble(1) < 0.0005);
      QVERIFY(m["lipGap"].isDouble() && m["eyelidGapLeft"].isDouble());
      yawLow = std::min(yawLow, m["gazeYaw"].toDouble()), yawHigh = std::max(yawHigh, m["gazeYaw"].toDouble());
    }
    QVERIFY2(yawHigh - yawLow > 0.02, qPrintable(QString("gaze yaw %1..%2").arg(yawLow).arg(yawHigh)));
    for (const auto b : root["blinks"].toArray()) {
      const double length = b.toObject()["end"].toDouble() - b.toObject()["start"].toDouble();
      QVERIFY(length >= 0.1 && length <= 0.4);
    }

    run = runAvatara({"say", "--avatar", sample(), "--script", script, "--still", "--no-blinks", "--metrics", metrics});
    QVERIFY2(run.code == 0, run.err.constData());
    file.close();
    QVERIFY(file.open(QIODevice::ReadOnly));
    root = QJsonDocument::fromJson(file.readAll()).object();
    QCOMPARE(root["blinks"].toArray().size(), 0);
    for (const auto f : root["frames"].toArray()) QCOMPARE(f.toObject()["blink"].toDouble(), 0.0);
    expectOneLineError(runAvatara({"say", "--avatar", sample(), "--text", "hi", "--metrics", dir.filePath("no/such/dir/m.json")}), 1,
                       "m.json");
  }

  // say --strokes draws each gesture at its stroke: a sheet of as many cells as the schedule has
  // gestures, the raised hand of the wave showing above the shoulders in the first.
  void sayDrawsEachGestureAtItsStroke() {
    QTemporaryDir dir;
    const QString db = dir.filePath("g.db");
    QCOMPARE(runAvatara({"db", "init", db, "--avatar", sample()}).code, 0);
    QCOMPARE(runAvatara({"db", "import", db, QString::fromStdString(avatara::test::sourcePath("samples/motions/wave.xml")),
                         QString::fromStdString(avatara::test::sourcePath("samples/motions/offer.xml")),
                         QString::fromStdString(avatara::test::sourcePath("samples/motions/rest.xml"))}).code, 0);
    QCOMPARE(runAvatara({"db", "build-graph", db}).code, 0);
    const QString sheet = dir.filePath("strokes.png");
    const Run run = runAvatara({"say", "--avatar", sample(), "--motion-db", db, "--view", "body", "--size", "120x160",
                                "--text", "Hello, here is your form.", "--strokes", sheet});
    QVERIFY2(run.code == 0, run.err.constData());
    const QImage image(sheet);
    QVERIFY(!image.isNull());
    QVERIFY2(image.width() >= 2 * 120 && image.width() < 4 * 120, qPrintable(QString("%1 px wide").arg(image.width())));
    expectOneLineError(runAvatara({"say", "--avatar", sample(), "--text", "Well.", "--strokes", dir.filePath("none.png")}), 1,
                       "no gesture");
  }

  void faceObjKeepsTheFilesVertexOrder() {
    QTemporaryDir dir;
    const QString obj = dir.filePath("smile.obj");
    const Run run = runAvatara({"face", "--avatar", sample(), "--au", "12:1", "--obj", obj});
    QVERIFY2(run.code == 0, run.err.constData());
    QFile file(obj);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().split('\n');
    QStringList objects;
    int vertices = 0;
    QByteArray firstVertex;
    for (const QByteArray& line : lines) {
      if (line.startsWith("o ")) objects << QString(line.mid(2));
      if (line.startsWith("v ")) {
        if (vertices == 0) firstVertex = line;
        ++vertices;
      }
    }
    QCOMPARE(objects.mid(0, 4), QStringList({"skin", "trousers", "shirt", "eyes"}));  // body and clothes, eyes, then accessories
    QVERIFY(objects.size() >= 3);
    QVERIFY(vertices > 13380 + 1064);
    QCOMPARE(firstVertex, QByteArray("v -0.033000 1.556500 0.134500"));  // human.dae's first position
  }

  void faceErrors() {
    expectOneLineError(runAvatara({"face", "--avatar", sample(), "--expression", "glee", "--json"}), 1, "no expression 'glee'");
    expectOneLineError(runAvatara({"face", "--avatar", sample(), "--viseme", "21", "--json"}), 2, "--viseme");
    expectOneLineError(runAvatara({"face", "--avatar", sample(), "--au", "12:2", "--json"}), 2, "--au");
    expectOneLineError(runAvatara({"face", "--avatar", sample(), "--au", "99:1", "--json"}), 1, "AU99 is not defined");
    expectOneLineError(runAvatara({"face", "--avatar", sample(), "--au", "12", "--viseme", "3", "--json"}), 2, "exactly one");
  }

  void faceSheet() {
    QTemporaryDir dir;
    const QString out = dir.filePath("visemes.png");
    const Run run = runAvatara({"face", "--avatar", sample(), "--sheet", "visemes", "--size", "96x96", "--out", out});
    QVERIFY2(run.code == 0, run.err.constData());
    QImage image(out);
    QCOMPARE(image.width(), 5 * 96);  // 20 visemes in rows of 5
    QVERIFY(image.height() > 4 * 96);
  }

  void bvhInfo() {
    const QString clip = QString::fromStdString(DataSearchPath::fromEnvironment().resolve("BVH/01_01.bvh", "/").value().string());
    const Run run = runAvatara({"bvh", "info", clip, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonObject root = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(root["joints"].toInt(), 31);
    QCOMPARE(root["frames"].toInt(), 2752);
    QVERIFY(std::abs(root["framesPerSecond"].toDouble() - 120.0) < 0.01);
    QTemporaryDir dir;
    QFile bad(dir.filePath("bad.bvh"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 zero\n");
    bad.close();
    expectOneLineError(runAvatara({"bvh", "info", bad.fileName()}), 1, bad.fileName() + ":4: expected an OFFSET value");
  }

  void rigWritesMarkersAndPlayRendersFrames() {
    // Work on a copy of the sample, so the repository's description is left alone.
    QTemporaryDir dir;
    const QString root = QString::fromStdString(avatara::test::sourcePath("samples"));
    QVERIFY(QProcess::execute("cp", {"-r", root, dir.path()}) == 0);
    const QString avatar = dir.filePath("samples/avatars/makehuman/avatar.xml");
    Run run = runAvatara({"rig", "--avatar", avatar, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    QFile written(avatar);
    QVERIFY(written.open(QIODevice::ReadOnly));
    const QByteArray text = written.readAll();
    QVERIFY(text.contains("<marker name=\"wrist_left\""));
    QVERIFY(text.contains("<face muscles="));  // the rest of the description is kept
    // The markers written are the ones used: loading again gives the same skeleton.
    run = runAvatara({"info", "--avatar", avatar, "--json"});
    QCOMPARE(run.code, 0);
    QCOMPARE(QJsonDocument::fromJson(run.out).object()["skeleton"].toObject()["joints"].toInt(), 65);

    const QString clip = QString::fromStdString(DataSearchPath::fromEnvironment().resolve("BVH/Boxing_Toes.bvh", "/").value().string());
    const QString frames = dir.filePath("frames");
    run = runAvatara({"play", "--avatar", avatar, "--clip", clip, "--from", "1", "--to", "2", "--fps", "4",
                      "--size", "96x128", "--out", frames, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    QCOMPARE(QJsonDocument::fromJson(run.out).object()["jointMap"].toString(), QString("biovision"));
    QCOMPARE(QDir(frames).entryList({"*.png"}).size(), 5);
    const QImage first(frames + "/frame_00000.png"), last(frames + "/frame_00004.png");
    QCOMPARE(first.size(), QSize(96, 128));
    QVERIFY(first != last);  // the avatar moved
  }

  // A gesture clip plays as it is, keyed on the avatar's biped: the wave raises the right hand
  // between its first frame and its stroke. A broken one names its file and line.
  void playShowsAGestureClip() {
    QTemporaryDir dir;
    const QString wave = QString::fromStdString(avatara::test::sourcePath("samples/motions/wave.xml"));
    const QString frames = dir.filePath("frames");
    Run run = runAvatara({"play", "--avatar", sample(), "--clip", wave, "--to", "0.6", "--fps", "5", "--size", "96x128",
                          "--out", frames, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonObject root = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(root["convention"].toString(), QString("avatara gesture clip"));
    QCOMPARE(root["frames"].toInt(), 4);
    QVERIFY(QImage(frames + "/frame_00000.png") != QImage(frames + "/frame_00003.png"));  // the arm rose

    QFile bad(dir.filePath("bad.xml"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("<gesture-clip version=\"1\" name=\"bad\" function=\"bad\">\n  <key time=\"0\"/>\n"
              "  <key time=\"1\"><joint name=\"head\" flex=\"20\"/></key>\n</gesture-clip>\n");
    bad.close();
    run = runAvatara({"play", "--avatar", sample(), "--clip", bad.fileName(), "--out", dir.filePath("none")});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains((bad.fileName() + ":3").toUtf8()), run.err.constData());
    QVERIFY(!QDir(dir.filePath("none")).exists());
  }

  void scheduleAndSay() {
    QTemporaryDir dir;
    const QString protocol = dir.filePath("hello.xml");
    Run run = runAvatara({"schedule", "--avatar", sample(), "--text", "Hello, Bob met Pam.", "--out", protocol});
    QVERIFY2(run.code == 0, run.err.constData());
    QFile file(protocol);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray xml = file.readAll();
    QVERIFY(xml.contains("<control-protocol version=\"1\""));
    QVERIFY(xml.contains("<viseme id=\"1\""));  // the b of Bob, the m of Pam
    QVERIFY(xml.contains("function=\"greeting\""));

    const QString video = dir.filePath("hello.mp4");
    run = runAvatara({"say", "--avatar", sample(), "--lang", "zh", "--text", "ni3 hao3", "--fps", "10", "--size", "64x64",
                      "--out", video, "--wav", dir.filePath("hello.wav")});
    QVERIFY2(run.code == 0, run.err.constData());
    // The video holds the speech and the 0.4 s after it, at 10 frames a second, and its sound
    // lasts as long as its picture.
    const double speech = double(QFileInfo(dir.filePath("hello.wav")).size() - 44) / 2.0 / 22050.0;
    QVERIFY2(speech > 0.4, qPrintable(QString("%1 s of speech").arg(speech)));
    const avatara::test::Media media = avatara::test::probeMedia(video);
    QCOMPARE(media.videoFrames, int(std::ceil((speech + 0.4) * 10.0 - 1e-9)));
    QVERIFY2(std::abs(media.audioDuration - media.videoDuration) < 0.05,
             qPrintable(QString("picture %1 s, sound %2 s").arg(media.videoDuration).arg(media.audioDuration)));
    // Its middle frame shows the face: skin, not the background of the corners.
    const QImage frame = avatara::test::videoFrame(video, 0.5 * media.videoDuration, dir.filePath("middle.png"));
    QCOMPARE(frame.size(), QSize(64, 64));
    const QColor centre = frame.pixelColor(32, 30), corner = frame.pixelColor(1, 1);
    QVERIFY2(centre.red() > corner.red() + 60 && centre.red() > centre.blue() + 30,
             qPrintable(QString("centre %1, corner %2").arg(centre.name(), corner.name())));

    QFile bad(dir.filePath("bad.xml"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("<script version=\"1\">\n  <sentence>Hello</sentense>\n</script>\n");
    bad.close();
    expectOneLineError(runAvatara({"say", "--avatar", sample(), "--script", bad.fileName(), "--out", dir.filePath("x.mp4")}), 1,
                       bad.fileName() + ":2:");
    QVERIFY(!QFile::exists(dir.filePath("x.mp4")));
    expectOneLineError(runAvatara({"say", "--avatar", sample(), "--text", "hi", "--lang", "fr", "--out", "x.mp4"}), 2, "--lang");
  }

  void renderToAnUnwritablePlaceFails() {
    QTemporaryDir dir;
    const QString out = dir.filePath("no/such/folder/face.png");
    expectOneLineError(runAvatara({"render", "--avatar", sample(), "--size", "64x64", "--out", out}), 1, out);
    QVERIFY(!QFile::exists(out));
  }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
