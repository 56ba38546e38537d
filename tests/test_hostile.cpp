// Hostile inputs through the real command line, one class of failure at a time (issue 17):
// numbers that are not numbers, numbers out of reason, inputs too large or too deep, a
// database whose contents lie, writes that cannot succeed, and messages that must name the
// real problem. Each input is made here, each run bounded in time (a hang fails) and memory
// (4 GB of address space); the assertion is the contract: exit 1 or 2 with one line naming the
// file or flag and the problem, no output under its final name, nothing changed in a database.
#include <QtTest>

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <sqlite3.h>

#include "test_support.h"

namespace fs = std::filesystem;

namespace {

struct Run {
  int code = -1;  // -1: killed after the time limit; -2: crashed
  QString out, err;
};

// The avatara command as a user runs it, in at most 4 GB of memory and `seconds`. Under
// AddressSanitizer (make sanitize), whose shadow memory needs terabytes of address space, the
// sanitizer's own resident-memory limit stands in for ulimit -v.
Run runAvatara(const QStringList& args, int seconds = 60, const QString& stdoutFile = {}) {
  QProcess process;
  process.setProgram("bash");
#ifdef AVATARA_SANITIZED
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("ASAN_OPTIONS", environment.value("ASAN_OPTIONS") + ":hard_rss_limit_mb=4096");
  process.setProcessEnvironment(environment);
  process.setArguments(QStringList{"-c", "exec \"$0\" \"$@\"", AVATARA_BINARY} + args);
  seconds *= 4;  // a debug build, instrumented
#else
  process.setArguments(QStringList{"-c", "ulimit -v 4194304; exec \"$0\" \"$@\"", AVATARA_BINARY} + args);
#endif
  if (!stdoutFile.isEmpty()) process.setStandardOutputFile(stdoutFile);
  process.start();
  Run run;
  if (!process.waitForFinished(seconds * 1000)) {
    process.kill();
    process.waitForFinished();
    return run;
  }
  run.code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
  run.out = QString::fromUtf8(process.readAllStandardOutput());
  run.err = QString::fromUtf8(process.readAllStandardError());
  return run;
}

// The contract for a refused input: the exit code, one line of error (warnings aside), and in
// it each of `mentions`; never a crash, an abort or a hang.
bool refused(const Run& run, int code, const QStringList& mentions, QString* why) {
  QStringList lines;
  for (const QString& line : run.err.split('\n', Qt::SkipEmptyParts))
    if (!line.contains(": warning: ") && !line.startsWith("frame ")) lines << line;
  QString problem;
  if (run.code != code) problem = QString("exit %1, expected %2").arg(run.code).arg(code);
  else if (lines.size() != 1) problem = QString("%1 lines of error, expected one").arg(lines.size());
  else if (run.err.contains("terminate called") || run.err.contains("Sanitizer")) problem = "aborted";
  for (const QString& m : mentions)
    if (problem.isEmpty() && !lines.value(0).contains(m)) problem = "the message does not mention '" + m + "'";
  if (!problem.isEmpty()) *why = problem + "; stderr: " + run.err.left(600);
  return problem.isEmpty();
}

#define QVERIFY_REFUSED(run, code, mentions)                       \
  do {                                                             \
    QString why_;                                                  \
    QVERIFY2(refused(run, code, mentions, &why_), qPrintable(why_)); \
  } while (0)

void writeFile(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

// A small BVH: a root with six channels and one child, three frames.
std::string smallBvh(const std::string& frameTime = "0.0333333", const std::string& value = "1.5", const std::string& frames = "3",
                     const char* eol = "\n") {
  std::string s = "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                  "  JOINT spine\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
                  "    End Site\n    {\n      OFFSET 0 10 0\n    }\n  }\n}\nMOTION\nFrames: " + frames + "\nFrame Time: " + frameTime + "\n";
  for (int f = 0; f < 3; ++f) s += "0 90 0 " + value + " 2 3 4 5 6\n";
  std::string out;
  for (char c : s) c == '\n' ? out += eol : out += c;
  return out;
}

}  // namespace

class TestHostile : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  fs::path work_, avatar_, db_;

  fs::path path(const std::string& name) const { return work_ / name; }

  // A fresh copy of the samples, to break one file of the avatar without touching the others.
  fs::path copyOfSamples(const std::string& name) const {
    const fs::path to = path(name);
    fs::remove_all(to);
    fs::copy(avatara::test::sourcePath("samples"), to, fs::copy_options::recursive);
    return to;
  }

  // A motion database with one authored gesture (a greeting) and its graph.
  fs::path makeDatabase(const std::string& name) const {
    const fs::path file = path(name);
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(file.string() + suffix);
    if (runAvatara({"db", "init", q(file), "--avatar", q(avatar_)}).code != 0) return {};
    if (runAvatara({"db", "import", q(file), q(fs::path(avatara::test::sourcePath("samples/motions/wave.xml")))}).code != 0) return {};
    return file;
  }

  static bool mountTmpfs(const fs::path& at, const char* options) {
    fs::create_directories(at);
    return ::mount("tmpfs", at.c_str(), "tmpfs", 0, options) == 0;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    work_ = dir_.path().toStdString();
    avatar_ = avatara::test::sampleAvatarPath();
    db_ = makeDatabase("gestures.db");
    QVERIFY(!db_.empty());
  }

  // Class 1: NaN, infinities and text that is not a number are refused by every numeric flag,
  // naming it (a range check `x < lo || x > hi` lets NaN through).
  void numericFlagsRefuseWhatIsNotAFiniteNumber_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("flag");
    const QString av = q(avatar_), db = q(db_), out = q(path("out.png")), mp4 = q(path("out.mp4"));
    const QString clip = "BVH/01_01.bvh";
    struct Case {
      QStringList args;
      QString flag;
    };
    const QList<Case> cases = {
        {{"face", "--avatar", av, "--expression", "joy", "--intensity", "%", "--out", out}, "--intensity"},
        {{"face", "--avatar", av, "--viseme", "%", "--out", out}, "--viseme"},
        {{"face", "--avatar", av, "--expression", "joy", "--size", "%x100", "--out", out}, "--size"},
        {{"render", "--avatar", av, "--samples", "%", "--out", out}, "--samples"},
        {{"play", "--avatar", av, "--clip", clip, "--from", "%", "--out", mp4}, "--from"},
        {{"play", "--avatar", av, "--clip", clip, "--to", "%", "--out", mp4}, "--to"},
        {{"play", "--avatar", av, "--clip", clip, "--fps", "%", "--out", mp4}, "--fps"},
        {{"play", "--avatar", av, "--clip", clip, "--angle", "%", "--out", mp4}, "--angle"},
        {{"say", "--avatar", av, "--text", "hi", "--fps", "%", "--out", mp4}, "--fps"},
        {{"say", "--avatar", av, "--text", "hi", "--angle", "%", "--out", mp4}, "--angle"},
        {{"say", "--avatar", av, "--text", "hi", "--seed", "%", "--out", mp4}, "--seed"},
        {{"schedule", "--avatar", av, "--text", "hi", "--fps", "%"}, "--fps"},
        {{"db", "init", q(path("new.db")), "--avatar", av, "--fps", "%"}, "--fps"},
        {{"db", "import", db, "--min", "%", clip}, "--min"},
        {{"db", "segment", db, "--clip", "%"}, "--clip"},
        {{"db", "annotate", db, "--unit", "%", "--function", "greeting"}, "--unit"},
        {{"db", "annotate", db, "--unit", "1", "--function", "greeting", "--intensity", "%"}, "--intensity"},
        {{"db", "annotate", db, "--unit", "1", "--function", "greeting", "--stroke", "%"}, "--stroke"},
        {{"db", "build-graph", db, "--threshold", "%"}, "--threshold"},
        {{"db", "build-graph", db, "--window", "%"}, "--window"},
        {{"db", "splice", db, "--request", "greeting@%"}, "--request"},
        {{"db", "splice", db, "--request", "greeting@0.5", "--duration", "%"}, "--duration"},
        {{"db", "export-eaf", db, "--clip", "%", "--out", q(path("x.eaf"))}, "--clip"},
    };
    for (const Case& c : cases)
      for (const char* value : {"nan", "inf", "-inf", "1e309", "+-1", "0x10", "2.5.1"}) {
        QStringList args = c.args;
        for (QString& a : args) a.replace("%", value);
        QTest::newRow(qPrintable(c.args.value(0) + " " + (c.args.value(0) == "db" ? c.args.value(1) + " " : "") + c.flag + " " + value))
            << args << c.flag;
      }
  }
  void numericFlagsRefuseWhatIsNotAFiniteNumber() {
    QFETCH(QStringList, args);
    QFETCH(QString, flag);
    const std::string before = readFile(db_);
    const Run run = runAvatara(args);
    QVERIFY_REFUSED(run, 2, QStringList{flag});
    QVERIFY(!fs::exists(path("out.png")) && !fs::exists(path("out.mp4")) && !fs::exists(path("new.db")));
    QVERIFY(readFile(db_) == before);
  }

  // Class 2: numbers of the right type and the wrong size: times, intensities and pauses in a
  // script, refused with the file, line and attribute; no schedule written.
  void scriptNumbersOutOfReasonAreRefused_data() {
    QTest::addColumn<QString>("script");
    QTest::addColumn<QString>("attribute");
    const QStringList templates = {
        "<script>\n<sentence>Hello <pause ms=\"%\"/> there.</sentence>\n</script>",
        "<script>\n<sentence>Hello <break time=\"%\"/> there.</sentence>\n</script>",
        "<script>\n<sentence><expression name=\"joy\" intensity=\"%\">Hello</expression> there.</sentence>\n</script>",
        "<script>\n<sentence><gesture function=\"greeting\" intensity=\"%\"/>Hello there.</sentence>\n</script>",
        "<bml id=\"b\">\n<speech id=\"s1\"><text>Hello there.</text></speech>\n<faceLexeme id=\"f\" lexeme=\"joy\" amount=\"%\" start=\"s1:start\"/>\n</bml>",
    };
    const QStringList attributes = {"ms", "time", "intensity", "intensity", "amount"};
    for (int i = 0; i < templates.size(); ++i)
      for (const char* value : {"nan", "inf", "1e308", "-50", "2147483647", "9999999s", "1e-3x"}) {
        QString script = templates[i];
        script.replace("%", value);
        QTest::newRow(qPrintable(attributes[i] + "=" + value + (i == 3 ? " (gesture)" : ""))) << script << attributes[i];
      }
  }
  void scriptNumbersOutOfReasonAreRefused() {
    QFETCH(QString, script);
    QFETCH(QString, attribute);
    const fs::path file = path("script.xml"), out = path("schedule.xml");
    writeFile(file, script.toStdString());
    fs::remove(out);
    const Run run = runAvatara({"schedule", "--avatar", q(avatar_), "--script", q(file), "--out", q(out)});
    const QString line = script.startsWith("<bml") ? ":3:" : ":2:";
    QVERIFY_REFUSED(run, 1, (QStringList{"script.xml" + line, "'" + attribute + "'"}));
    QVERIFY(!fs::exists(out));
  }

  void motionNumbersOutOfReasonAreRefused_data() {
    QTest::addColumn<QString>("bvh");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("a frame time of 11 days") << QString::fromStdString(smallBvh("1000000")) << "frame time";
    QTest::newRow("no frame time") << QString::fromStdString(smallBvh("0")) << "frame time";
    QTest::newRow("a negative frame time") << QString::fromStdString(smallBvh("-1")) << "frame time";
    QTest::newRow("a NaN frame time") << QString::fromStdString(smallBvh("nan")) << "frame time";
    QTest::newRow("a frame time of a nanosecond") << QString::fromStdString(smallBvh("1e-9")) << "frame time";
    QTest::newRow("text after the frame time") << QString::fromStdString(smallBvh("0.0333 garbage")) << "garbage";
    QTest::newRow("a billion frames claimed") << QString::fromStdString(smallBvh("0.0333", "1.5", "1000000000")) << "frames";
    QTest::newRow("+-1") << QString::fromStdString(smallBvh("0.0333", "+-1")) << "+-1";
    QTest::newRow("a rotation of 1e30 degrees") << QString::fromStdString(smallBvh("0.0333", "1e30")) << "out of range";
    QTest::newRow("an offset of 1e30") << QString::fromStdString(smallBvh()).replace("OFFSET 0 10 0\n    CHANNELS", "OFFSET 0 1e30 0\n    CHANNELS")
                                       << "out of range";
    QTest::newRow("a NaN channel") << QString::fromStdString(smallBvh("0.0333", "nan")) << "nan";
  }
  void motionNumbersOutOfReasonAreRefused() {
    QFETCH(QString, bvh);
    QFETCH(QString, mentions);
    const fs::path file = path("motion.bvh");
    writeFile(file, bvh.toStdString());
    QVERIFY_REFUSED(runAvatara({"bvh", "info", q(file)}), 1, (QStringList{"motion.bvh:", mentions}));
    // And the database it would go into is left as it was.
    const std::string before = readFile(db_);
    QVERIFY_REFUSED(runAvatara({"db", "import", q(db_), q(file)}), 1, (QStringList{"motion.bvh:", mentions}));
    QVERIFY(readFile(db_) == before);
  }

  void requestsOutOfReasonAreRefused() {
    for (const char* request : {"greeting@1e9", "greeting@1e300", "greeting@-1", "greeting@0.5:7", "greeting@0.5:nan"})
      QVERIFY_REFUSED(runAvatara({"db", "splice", q(db_), "--request", request, "--out", q(path("s.bvh"))}), 2, QStringList{"--request"});
    QVERIFY_REFUSED(runAvatara({"db", "splice", q(db_), "--duration", "86400", "--out", q(path("s.bvh"))}), 2, QStringList{"--duration"});
    QVERIFY(!fs::exists(path("s.bvh")));
  }

  void authoredNumbersOutOfReasonAreRefused() {
    // An elasticity that overflows the deformation (it wrote inf into an OBJ), and one that
    // moves skin further than the muscle reaches.
    for (const char* k : {"3e38", "1"}) {
      const fs::path samples = copyOfSamples("elastic");
      const fs::path layout = samples / "avatars/makehuman/face/muscles.xml";
      std::string text = readFile(layout);
      const std::size_t at = text.find("elasticity=\"", text.find("<linear"));
      text.replace(at, text.find('"', at + 12) - at, std::string("elasticity=\"") + k);
      writeFile(layout, text);
      const Run run = runAvatara({"face", "--avatar", q(samples / "avatars/makehuman/avatar.xml"), "--expression", "joy", "--obj", q(path("joy.obj")),
                               "--out", q(path("joy.png"))});
      QVERIFY_REFUSED(run, 1, (QStringList{"muscles.xml:", "'elasticity'"}));
      QVERIFY(!fs::exists(path("joy.obj")));
    }
  }

  // Classes 3–5: inputs that made the process abort, overflow its stack, or read without end.
  void foldersDevicesAndHugeFilesAreRefusedByName() {
    const fs::path huge = path("huge.xml");
    { std::ofstream(huge) << "<script>"; }
    fs::resize_file(huge, std::uintmax_t(5) << 30);  // 5 GB, sparse
    const QString av = q(avatar_);
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", av, "--script", q(work_)}), 1, (QStringList{q(work_), "folder"}));
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", av, "--script", "/dev/zero"}), 1, (QStringList{"/dev/zero", "larger than"}));
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", av, "--script", q(huge)}), 1, (QStringList{"huge.xml", "larger than"}));
    QVERIFY_REFUSED(runAvatara({"info", "--avatar", q(work_)}), 1, (QStringList{q(work_), "folder"}));
    QVERIFY_REFUSED(runAvatara({"info", "--avatar", q(huge)}), 1, (QStringList{"huge.xml", "larger than"}));
    QVERIFY_REFUSED(runAvatara({"bvh", "info", q(work_)}), 1, (QStringList{q(work_), "folder"}));
    QVERIFY_REFUSED(runAvatara({"db", "import", q(db_), q(work_)}), 1, (QStringList{q(work_), "folder"}));
    QVERIFY_REFUSED(runAvatara({"read", "--avatar", av, "--file", "/dev/zero"}), 1, (QStringList{"/dev/zero", "larger than"}));
    fs::remove(huge);
  }

  void deepNestingIsRefusedNotRecursedInto() {
    const std::size_t depth = 100000;
    std::string open, close;
    for (std::size_t i = 0; i < depth; ++i) open += "<emphasis>", close += "</emphasis>";
    writeFile(path("deep.xml"), "<script><sentence>" + open + "hi" + close + "</sentence></script>");
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", q(avatar_), "--script", q(path("deep.xml"))}), 1,
                    (QStringList{"deep.xml:1:", "deeper than 128"}));
    std::string parts, closing;
    for (std::size_t i = 0; i < depth; ++i) parts += "<part>", closing += "</part>";
    writeFile(path("deep-avatar.xml"), "<avatar version=\"1\">" + parts + closing + "</avatar>");
    QVERIFY_REFUSED(runAvatara({"info", "--avatar", q(path("deep-avatar.xml"))}), 1, (QStringList{"deep-avatar.xml:1:", "deeper than 128"}));
    std::string joints = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    for (std::size_t i = 0; i < depth; ++i) joints += "JOINT j\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    writeFile(path("deep.bvh"), joints);
    QVERIFY_REFUSED(runAvatara({"bvh", "info", q(path("deep.bvh"))}), 1, QStringList{"deep.bvh:"});
  }

  void everyStageIsBoundedInItsInput() {
    const QString av = q(avatar_);
    std::string words;
    for (int i = 0; i < 200000; ++i) words += " word";
    writeFile(path("long.xml"), "<script><sentence>" + words + "</sentence></script>");
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", av, "--script", q(path("long.xml"))}), 1, (QStringList{"long.xml:1:", "at most 2000"}));
    std::string speeches;
    for (int i = 0; i < 20000; ++i) speeches += "<speech id=\"s" + std::to_string(i) + "\"><text>hi</text></speech>";
    writeFile(path("many.bml"), "<bml>" + speeches + "</bml>");
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", av, "--script", q(path("many.bml"))}), 1, (QStringList{"many.bml:1:", "at most 2000"}));
    std::string stages;
    for (int i = 0; i < 5000; ++i) stages += "<stage name=\"parse\"/>";
    writeFile(path("pipeline.xml"), "<pipeline version=\"1\">" + stages + "</pipeline>");
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", av, "--text", "hi", "--config", q(path("pipeline.xml"))}), 1,
                    (QStringList{"pipeline.xml:", "64"}));
    // 200,000 expressions load in well under the time limit (the duplicate check is not
    // quadratic) and every one is listed.
    const fs::path samples = copyOfSamples("many-expressions");
    const fs::path expressions = samples / "avatars/makehuman/face/expressions.xml";
    std::string text = readFile(expressions), extra;
    for (int i = 0; i < 200000; ++i) extra += "<expression name=\"x" + std::to_string(i) + "\"><au id=\"12\" intensity=\"0.5\"/></expression>\n";
    text.insert(text.rfind("</expressions>"), extra);
    writeFile(expressions, text);
    const Run listed = runAvatara({"face", "--avatar", q(samples / "avatars/makehuman/avatar.xml"), "--list", "expressions"}, 60);
    QCOMPARE(listed.code, 0);
    QVERIFY(listed.out.count('\n') >= 200000);
  }

  // Class 6: a database whose bytes or rows were changed behind its back.
  void damagedFrameDataIsFoundAndNotPlayed() {
    const fs::path db = makeDatabase("damaged.db");
    sqlite3* raw = nullptr;
    QCOMPARE(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
    // 256 bytes inside the greeting's frames, changed as a failing disk would.
    sqlite3_blob* blob = nullptr;
    QCOMPARE(sqlite3_blob_open(raw, "main", "clips", "frames", 1, 1, &blob), SQLITE_OK);
    std::string noise(256, '\0');
    for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = char(i * 37 + 11);
    QCOMPARE(sqlite3_blob_write(blob, noise.data(), int(noise.size()), 100), SQLITE_OK);
    sqlite3_blob_close(blob);
    sqlite3_close(raw);
    const Run checked = runAvatara({"db", "check", q(db)});  // a report on standard output
    QCOMPARE(checked.code, 1);
    QVERIFY2(checked.out.contains("clip 1: frame data is damaged"), qPrintable(checked.out));
    QVERIFY_REFUSED(runAvatara({"db", "splice", q(db), "--request", "greeting@0.5", "--out", q(path("s.bvh"))}), 1,
                    (QStringList{"damaged.db", "clip 1", "damaged"}));
    QVERIFY(!fs::exists(path("s.bvh")));
  }

  void rowsOutOfRangeAreRefusedWhereRead() {
    const fs::path db = makeDatabase("lying.db");
    sqlite3* raw = nullptr;
    QCOMPARE(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
    QCOMPARE(sqlite3_exec(raw, "UPDATE phases SET frame = 1e308 WHERE sync_point = 'stroke'", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(raw);
    QVERIFY_REFUSED(runAvatara({"db", "splice", q(db), "--request", "greeting@0.5", "--out", q(path("s.bvh"))}), 1,
                    (QStringList{"lying.db", "unit", "stroke", "1e+308"}));
    const Run checked = runAvatara({"db", "check", q(db)});
    QCOMPARE(checked.code, 1);
    QVERIFY2(checked.out.contains("a sync point lies outside its unit"), qPrintable(checked.out));
  }

  void aDatabaseOnAReadOnlyFileSystemIsRead() {
    const fs::path at = path("readonly");
    if (!mountTmpfs(at, "size=8m")) QSKIP("cannot mount a file system here (not root)");
    fs::copy_file(db_, at / "gestures.db");
    QVERIFY(runAvatara({"db", "check", q(at / "gestures.db")}).code == 0);  // leaves no -wal or -shm
    QVERIFY(::mount(nullptr, at.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) == 0);
    const Run listed = runAvatara({"db", "list", q(at / "gestures.db")});
    const Run spliced = runAvatara({"db", "splice", q(at / "gestures.db"), "--request", "greeting@0.5", "--out", q(path("ro.bvh"))});
    const Run annotated = runAvatara({"db", "annotate", q(at / "gestures.db"), "--unit", "1", "--function", "greeting"});
    ::umount(at.c_str());
    QCOMPARE(listed.code, 0);
    QVERIFY(listed.out.contains("wave"));
    QCOMPARE(spliced.code, 0);
    QVERIFY_REFUSED(annotated, 1, (QStringList{"gestures.db", "readonly"}));
  }

  // Class 7: writes that cannot succeed fail, and replace nothing that is not a regular file.
  void writesThatCannotSucceedFail() {
    const QString av = q(avatar_);
    struct stat before {};
    QCOMPARE(::stat("/dev/full", &before), 0);
    const QList<QStringList> commands = {
        {"schedule", "--avatar", av, "--text", "hi", "--out", "/dev/full"},
        {"render", "--avatar", av, "--size", "64x64", "--out", "/dev/full"},
        {"face", "--avatar", av, "--expression", "joy", "--size", "64x64", "--out", "/dev/full"},
        {"db", "splice", q(db_), "--request", "greeting@0.5", "--out", "/dev/full"},
        {"db", "export-eaf", q(db_), "--clip", "1", "--out", "/dev/full"},
        {"rig", "--avatar", av, "--out", "/dev/full"},
    };
    for (const QStringList& args : commands) {
      QVERIFY_REFUSED(runAvatara(args), 1, QStringList{"/dev/full"});
      struct stat after {};
      QCOMPARE(::stat("/dev/full", &after), 0);
      QVERIFY(S_ISCHR(after.st_mode) && after.st_rdev == before.st_rdev);
    }
    // Standard output that does not arrive.
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", av, "--text", "hi"}, 60, "/dev/full"), 1, QStringList{"standard output"});
    QVERIFY_REFUSED(runAvatara({"face", "--avatar", av, "--list", "expressions"}, 60, "/dev/full"), 1, QStringList{"standard output"});
    // A folder where the file should go stays a folder.
    fs::create_directories(path("taken"));
    QVERIFY_REFUSED(runAvatara({"schedule", "--avatar", av, "--text", "hi", "--out", q(path("taken"))}), 1, QStringList{"taken"});
    QVERIFY(fs::is_directory(path("taken")));
  }

  void aFullDiskLeavesNothingBehind() {
    const fs::path full = path("full");
    if (!mountTmpfs(full, "size=64k")) QSKIP("cannot mount a file system here (not root)");
    { std::ofstream fill(full / "fill", std::ios::binary); std::string block(4096, 'x'); while (fill.write(block.data(), 4096)) {} }
    const QString av = q(avatar_);
    const Run schedule = runAvatara({"schedule", "--avatar", av, "--text", "hi", "--out", q(full / "s.xml")});
    const Run render = runAvatara({"render", "--avatar", av, "--size", "64x64", "--out", q(full / "r.png")});
    const Run init = runAvatara({"db", "init", q(full / "x.db"), "--avatar", av});
    const Run frames = runAvatara({"play", "--avatar", av, "--clip", "BVH/01_01.bvh", "--to", "0.2", "--size", "64x64", "--out", q(full / "frames")});
    const Run rig = runAvatara({"rig", "--avatar", av, "--out", q(full / "copy/avatar.xml")});
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(full))
      if (e.path().filename() != "fill") left.push_back(e.path().filename().string());
    ::umount(full.c_str());
    QVERIFY_REFUSED(schedule, 1, (QStringList{"s.xml", "No space left"}));
    QVERIFY_REFUSED(render, 1, (QStringList{"r.png", "No space left"}));
    QVERIFY_REFUSED(init, 1, (QStringList{"x.db"}));
    QVERIFY_REFUSED(frames, 1, (QStringList{"No space left"}));
    QVERIFY_REFUSED(rig, 1, (QStringList{"No space left"}));
    QVERIFY2(left.empty(), left.empty() ? "" : ("left behind: " + left.front()).c_str());
  }

  // Class 8: messages that name the real problem.
  void messagesNameTheRealProblem() {
    // A muscle that mirrors itself is the layout's mistake, not the knowledge base's.
    const fs::path samples = copyOfSamples("self-mirror");
    const fs::path layout = samples / "avatars/makehuman/face/muscles.xml";
    std::string text = readFile(layout);
    const std::size_t at = text.find("mirror=\"frontalis_inner_right\"");
    QVERIFY(at != std::string::npos);
    text.replace(at, 30, "mirror=\"frontalis_inner_left\"");
    writeFile(layout, text);
    QVERIFY_REFUSED(runAvatara({"face", "--avatar", q(samples / "avatars/makehuman/avatar.xml"), "--list", "expressions"}), 1,
                    (QStringList{"muscles.xml:", "frontalis_inner_left", "itself"}));
    // A BVH with old Mac line ends is read as the same motion, not "0 of 3 frames".
    writeFile(path("cr.bvh"), smallBvh("0.0333333", "1.5", "3", "\r"));
    writeFile(path("lf.bvh"), smallBvh());
    const Run cr = runAvatara({"bvh", "info", q(path("cr.bvh")), "--json"});
    const Run lf = runAvatara({"bvh", "info", q(path("lf.bvh")), "--json"});
    QCOMPARE(cr.code, 0);
    QCOMPARE(QString(cr.out).replace("cr.bvh", "lf.bvh"), lf.out);
  }

  // The audio and video tracks of a video end together (within one frame).
  void videoAndSoundEndTogether() {
    const fs::path video = path("hello.mp4");
    const Run said = runAvatara({"say", "--avatar", q(avatar_), "--text", "Hello, and welcome to the help desk.", "--size", "160x160",
                              "--out", q(video)}, 180);
    QVERIFY2(said.code == 0, qPrintable(said.err));
    QProcess probe;
    probe.start("ffprobe", {"-v", "error", "-show_entries", "stream=codec_type,duration", "-of", "csv=p=0", q(video)});
    QVERIFY(probe.waitForFinished(30000));
    double videoSeconds = -1, audioSeconds = -1;
    for (const QString& line : QString::fromUtf8(probe.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts)) {
      const QStringList fields = line.split(',');
      (fields.value(0) == "video" ? videoSeconds : audioSeconds) = fields.value(1).toDouble();
    }
    QVERIFY(videoSeconds > 1.0 && audioSeconds > 1.0);
    QVERIFY2(std::abs(videoSeconds - audioSeconds) <= 1.0 / 30.0, qPrintable(QString("video %1 s, audio %2 s").arg(videoSeconds).arg(audioSeconds)));
  }
};

QTEST_GUILESS_MAIN(TestHostile)
#include "test_hostile.moc"
