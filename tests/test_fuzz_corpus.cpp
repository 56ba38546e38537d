// The fuzz targets' functions over their seed corpora (fuzz/seeds.sh) and over every input that
// once crashed a reader (tests/corpus/<target>/). A broken promise aborts, and the suite fails.
#include <QtTest>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

extern "C" {
int avatara_replay_bvh(const std::uint8_t*, std::size_t);
int avatara_replay_face(const std::uint8_t*, std::size_t);
int avatara_replay_script(const std::uint8_t*, std::size_t);
int avatara_replay_control_protocol(const std::uint8_t*, std::size_t);
int avatara_replay_description(const std::uint8_t*, std::size_t);
int avatara_replay_motion_database(const std::uint8_t*, std::size_t);
int avatara_replay_eaf(const std::uint8_t*, std::size_t);
}

namespace {

using Entry = int (*)(const std::uint8_t*, std::size_t);

const std::map<std::string, Entry>& targets() {
  static const std::map<std::string, Entry> all = {
      {"bvh", avatara_replay_bvh},
      {"face", avatara_replay_face},
      {"script", avatara_replay_script},
      {"control_protocol", avatara_replay_control_protocol},
      {"description", avatara_replay_description},
      {"motion_database", avatara_replay_motion_database},
      {"eaf", avatara_replay_eaf},
  };
  return all;
}

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

class TestFuzzCorpus : public QObject {
  Q_OBJECT

  QTemporaryDir seeds_;

 private slots:
  void initTestCase() {
    QProcess make;
    make.start("bash", {QString(AVATARA_SOURCE_DIR) + "/fuzz/seeds.sh", seeds_.path(), AVATARA_BINARY});
    QVERIFY(make.waitForFinished(120000));
    QVERIFY2(make.exitCode() == 0, make.readAllStandardError().constData());
  }

  void everySeedAndKnownCrashIsReadOrRefused_data() {
    QTest::addColumn<QString>("target");
    QTest::addColumn<QString>("file");
    std::size_t crashes = 0;
    for (const auto& [target, entry] : targets()) {
      std::size_t seeds = 0;
      for (const fs::path& folder : {fs::path(seeds_.path().toStdString()) / target, fs::path(AVATARA_SOURCE_DIR) / "tests/corpus" / target}) {
        if (!fs::is_directory(folder)) continue;
        for (const auto& file : fs::directory_iterator(folder)) {
          const bool known = folder.parent_path().filename() == "corpus";
          (known ? crashes : seeds) += 1;
          QTest::newRow((target + (known ? " crash " : " seed ") + file.path().filename().string()).c_str())
              << QString::fromStdString(target) << QString::fromStdString(file.path().string());
        }
      }
      QVERIFY2(seeds > 0, ("no seed for the " + target + " target").c_str());
    }
    qInfo("%zu inputs that once crashed a reader", crashes);
  }

  void everySeedAndKnownCrashIsReadOrRefused() {
    QFETCH(QString, target);
    QFETCH(QString, file);
    const std::string bytes = readBytes(file.toStdString());
    QCOMPARE(targets().at(target.toStdString())(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
  }
};

QTEST_GUILESS_MAIN(TestFuzzCorpus)
#include "test_fuzz_corpus.moc"
