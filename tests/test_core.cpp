// runtime/core: files written atomically (a reader sees the old file or the new one; a full disk
// or a folder in the way is an error, not a truncated file), numbers from users (NaN, infinities
// and trailing junk refused), JSON as programs read it, the easing every envelope uses.
#include <QtTest>

#include <cmath>
#include <csignal>
#include <fstream>

#include <sys/resource.h>

#include "runtime/core/angles.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/easing.h"
#include "runtime/core/json_writer.h"
#include "runtime/core/number.h"

using namespace avatara;

namespace {

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::size_t filesIn(const std::filesystem::path& folder) {
  return std::size_t(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()));
}

}  // namespace

class TestCore : public QObject {
  Q_OBJECT

 private slots:
  void atomicWriteReplacesTheWholeFile() {
    QTemporaryDir dir;
    const std::filesystem::path file = dir.filePath("a.txt").toStdString();
    QVERIFY(writeFileAtomically(file, "first version, longer than the second").ok());
    QVERIFY(writeFileAtomically(file, "second").ok());
    QCOMPARE(slurp(file), std::string("second"));
    QCOMPARE(filesIn(dir.path().toStdString()), std::size_t(1));  // no temporary left beside it
  }

  void anUncommittedFileLeavesTheOldOne() {
    QTemporaryDir dir;
    const std::filesystem::path file = dir.filePath("a.txt").toStdString();
    QVERIFY(writeFileAtomically(file, "old").ok());
    {
      auto open = AtomicFile::open(file);
      QVERIFY(open.ok());
      QVERIFY(open->write("new, never committed").ok());
    }
    QCOMPARE(slurp(file), std::string("old"));
    QCOMPARE(filesIn(dir.path().toStdString()), std::size_t(1));
  }

  void refusesToReplaceWhatIsNotARegularFile() {
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkdir("folder"));
    const auto status = writeFileAtomically(dir.filePath("folder").toStdString(), "x");
    QVERIFY(!status.ok());
    QVERIFY2(status.error().message.find("not a regular file") != std::string::npos, status.error().message.c_str());
    QVERIFY(QFileInfo(dir.filePath("folder")).isDir());
    QVERIFY(!writeFileAtomically("/dev/null", "x").ok());  // a device is not ours to replace
  }

  void aSymbolicLinkIsFollowed() {
    QTemporaryDir dir;
    const std::filesystem::path target = dir.filePath("target.txt").toStdString(), link = dir.filePath("link.txt").toStdString();
    QVERIFY(writeFileAtomically(target, "old").ok());
    std::filesystem::create_symlink(target, link);
    QVERIFY(writeFileAtomically(link, "new").ok());
    QVERIFY(std::filesystem::is_symlink(link));
    QCOMPARE(slurp(target), std::string("new"));
  }

  void aShortWriteIsAnErrorAndTheOldFileStays() {
    // The file-size limit makes write() stop short, as a full disk does.
    QTemporaryDir dir;
    const std::filesystem::path file = dir.filePath("big.bin").toStdString();
    QVERIFY(writeFileAtomically(file, "old").ok());
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit small = old;
    small.rlim_cur = 4096;
    QVERIFY(setrlimit(RLIMIT_FSIZE, &small) == 0);
    const auto status = writeFileAtomically(file, std::string(100000, 'x'));
    setrlimit(RLIMIT_FSIZE, &old);
    QVERIFY(!status.ok());
    QVERIFY2(status.error().message.rfind(file.string() + ": cannot write", 0) == 0, status.error().message.c_str());
    QCOMPARE(slurp(file), std::string("old"));
    QCOMPARE(filesIn(dir.path().toStdString()), std::size_t(1));
  }

  void reservedFilesAreFilledByOthers() {
    QTemporaryDir dir;
    const std::filesystem::path file = dir.filePath("video.mp4").toStdString();
    auto reserved = AtomicFile::reserve(file);
    QVERIFY(reserved.ok());
    QCOMPARE(reserved->temporary().extension().string(), std::string(".mp4"));  // writers pick formats by it
    std::ofstream(reserved->temporary()) << "made by another program";
    QVERIFY(!std::filesystem::exists(file));
    QVERIFY(reserved->commit().ok());
    QCOMPARE(slurp(file), std::string("made by another program"));
  }

  void numbersAreWholeAndFinite() {
    double d = 7;
    QVERIFY(parseNumber("0.25", d) && d == 0.25);
    QVERIFY(parseNumber("+3", d) && d == 3);
    QVERIFY(parseNumber("-1e-3", d) && d == -1e-3);
    for (const char* bad : {"nan", "NaN", "inf", "-inf", "1e400", "", "1.5x", " 2", "0x10", "++1", "+-1"}) {
      d = 7;
      QVERIFY2(!parseNumber(bad, d), bad);
      QCOMPARE(d, 7.0);  // untouched
    }
    float f = 0;
    QVERIFY(!parseNumber("1e39", f));  // out of float's range
    int i = 0;
    QVERIFY(parseNumber("42", i) && i == 42);
    QVERIFY(!parseNumber("4.2", i));
    QVERIFY(parseNumber("0.5", d, 0.0, 1.0) && d == 0.5);
    QVERIFY(!parseNumber("1.5", d, 0.0, 1.0));
    QVERIFY(!parseNumber("nan", d, 0.0, 1.0));
  }

  void jsonIsWhatAParserReadsBack() {
    JsonWriter json;
    json.beginObject().key("text").value("quote \" backslash \\ newline \n tab \t bell \x07").key("n").value(0.1);
    json.key("nan").value(std::nan("")).key("list").beginArray().value(1).value(true).null().endArray();
    json.key("empty").beginObject().endObject().key("nested").beginArray().beginObject().key("a").value(2.5).endObject().endArray();
    json.endObject();
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json.text()), &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString() + "\n" + QString::fromStdString(json.text())));
    const QJsonObject root = doc.object();
    QCOMPARE(root["text"].toString(), QString("quote \" backslash \\ newline \n tab \t bell \x07"));
    QCOMPARE(root["n"].toDouble(), 0.1);
    QVERIFY(root["nan"].isNull());
    QCOMPARE(root["list"].toArray().size(), 3);
    QVERIFY(root["empty"].toObject().isEmpty());
    QCOMPARE(root["nested"].toArray()[0].toObject()["a"].toDouble(), 2.5);
  }

  void easingAndAngles() {
    QCOMPARE(smoothstep(0.0), 0.0);
    QCOMPARE(smoothstep(1.0), 1.0);
    QCOMPARE(smoothstep(0.5), 0.5);
    QCOMPARE(smoothstep(-3.0), 0.0);
    QCOMPARE(smoothstep(7.0), 1.0);
    // C¹: the slope vanishes at both ends.
    QVERIFY(smoothstep(1e-4) < 1e-7 && 1.0 - smoothstep(1.0 - 1e-4) < 1e-7);
    QCOMPARE(smoothstep(2.0, 4.0, 3.0), 0.5);
    QVERIFY(std::abs(radians(180.0) - kPi) < 1e-15);
    QVERIFY(std::abs(degrees(radians(37.5f)) - 37.5f) < 1e-4f);
  }
};

QTEST_APPLESS_MAIN(TestCore)
#include "test_core.moc"
