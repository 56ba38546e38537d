// Data files are found next to the file naming them, then on $AVATARA_DATA_PATH, then in the
// system folders; a miss names every folder searched.
#include <QtTest>

#include <fstream>

#include "runtime/core/data_path.h"

namespace fs = std::filesystem;
using avatara::DataSearchPath;

class TestDataPath : public QObject {
  Q_OBJECT
 private slots:
  void splitsColonLists() {
    const auto folders = avatara::splitSearchPath("/a::/b/c:");
    QCOMPARE(folders.size(), std::size_t(2));
    QCOMPARE(folders[0].string(), std::string("/a"));
    QCOMPARE(folders[1].string(), std::string("/b/c"));
  }

  void searchOrder() {
    QTemporaryDir dir;
    const fs::path root = dir.path().toStdString();
    fs::create_directories(root / "near");
    fs::create_directories(root / "first");
    fs::create_directories(root / "second");
    std::ofstream(root / "near" / "a.obj") << "near";
    std::ofstream(root / "second" / "a.obj") << "second";
    std::ofstream(root / "second" / "b.obj") << "second";
    std::ofstream(root / "first" / "b.obj") << "first";
    const DataSearchPath path({root / "first", root / "second"});
    const fs::path referrer = root / "near" / "avatar.xml";

    auto a = path.resolve("a.obj", referrer);
    QVERIFY(a.ok());
    QCOMPARE(a->string(), (root / "near" / "a.obj").string());
    auto b = path.resolve("b.obj", referrer);
    QVERIFY(b.ok());
    QCOMPARE(b->string(), (root / "first" / "b.obj").string());

    auto missing = path.resolve("c.obj", referrer);
    QVERIFY(!missing.ok());
    const std::string& message = missing.error().message;
    QVERIFY(message.find("'c.obj'") != std::string::npos);
    QVERIFY(message.find((root / "second").string()) != std::string::npos);
  }

  void environmentComesBeforeSystemFolders() {
    qputenv("AVATARA_DATA_PATH", "/x/one:/x/two");
    const auto path = DataSearchPath::fromEnvironment();
    QVERIFY(path.folders().size() >= 2);
    QCOMPARE(path.folders()[0].string(), std::string("/x/one"));
    QCOMPARE(path.folders()[1].string(), std::string("/x/two"));
    qunsetenv("AVATARA_DATA_PATH");
  }
};

QTEST_APPLESS_MAIN(TestDataPath)
#include "test_data_path.moc"
