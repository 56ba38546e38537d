// The .avatara package as its users meet it: `avatara export` packs the sample with its motion
// database; the package alone gives the same avatar — every frame of a spoken sentence with
// spliced gestures within 1e-6 m of the folder's, the same schedule through the pipeline —
// `avatara info` lists it, `avatara unpack` writes it out as an editable folder that packs to
// the same contents; packages from a newer Avatara, foreign SQLite files, truncated or damaged
// files and entries naming paths outside the package are refused with clear messages; a killed
// export leaves no half package.
#include <QImage>
#include <QtTest>

#include <csignal>
#include <cmath>

#include <xxhash.h>

#include "cli_support.h"
#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "motiondb/sqlite.h"
#include "package/package.h"
#include "plugins/assimp/assimp_importer.h"
#include "plugins/espeak/espeak_engine.h"
#include "runtime/body/rig.h"
#include "runtime/core/file_reading.h"
#include "runtime/io/native_scene.h"
#include "runtime/model/description_copy.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/player/performance_player.h"
#include "fixtures/motion_database.h"
#include "test_support.h"

using namespace avatara;

namespace {

Result<model::Avatar> load(const QString& file) {
  const plugins::AssimpImporter importer;
  return package::loadAvatar(file.toStdString(), importer, DataSearchPath::fromEnvironment());
}

// Runs SQL on a copy of the package, as a forger would.
void forge(const QString& file, const std::string& sql) {
  auto db = motiondb::Connection::open(file.toStdString(), motiondb::Connection::Mode::ReadWrite);
  QVERIFY(db.ok());
  QVERIFY2(db->execute(sql).ok(), sql.c_str());
}

std::string hashOf(const std::string& bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", (unsigned long long)h.high64, (unsigned long long)h.low64);
  return text;
}

}  // namespace

class TestPackage : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QString db_, package_;

 private slots:
  void initTestCase() {
    // The motion database: rest, a wave and an offer, from the sample captures.
    db_ = dir_.filePath("gestures.db");
    {
      motiondb::Database db = test::makeDatabase(db_);
      test::importGestures(db, {"rest.xml", "wave.xml", "offer.xml"});
      if (QTest::currentTestFailed()) return;
    }

    package_ = dir_.filePath("sample.avatara");
    const auto run = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--motion-db", db_,
                                       "--out", package_, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonObject report = QJsonDocument::fromJson(run.out).object();
    QStringList kinds;
    for (const QJsonValue& e : report["entries"].toArray()) kinds << e.toObject()["kind"].toString();
    for (const char* kind : {"description", "mesh", "face", "skeleton", "joint-maps", "phonemes", "behaviour-rules", "reading", "motion-db"})
      QVERIFY2(kinds.contains(kind), kind);
    QVERIFY(!QFileInfo::exists(package_ + ".partial"));
  }

  void theFileIsAnSqlitePackageWithItsIdentity() {
    auto db = motiondb::Connection::open(package_.toStdString(), motiondb::Connection::Mode::ReadOnly);
    QVERIFY(db.ok());
    QCOMPARE(*db->scalar("PRAGMA application_id"), (long long)package::kApplicationId);
    QCOMPARE(*db->scalar("PRAGMA user_version"), (long long)package::kFormatVersion);
    // Nothing in it points outside: every entry is relative and inside.
    auto entries = db->prepare("SELECT path FROM entries");
    QVERIFY(entries.ok());
    while (*entries->step()) {
      const QString path = QString::fromStdString(entries->text(0));
      QVERIFY2(!path.startsWith('/') && !path.contains(".."), qPrintable(path));
    }
    const auto info = test::runAvatara({"info", "--avatar", package_, "--json"});
    QVERIFY2(info.code == 0, info.err.constData());
    const QJsonObject report = QJsonDocument::fromJson(info.out).object();
    QVERIFY(report["package"].toObject()["entries"].toArray().size() >= 10);
    QCOMPARE(report["package"].toObject()["avatar"].toString(), QString("MakeHuman"));
  }

  // The heart of it: the package plays as the folder does.
  void aSpokenSentenceWithGesturesPlaysTheSameFromThePackage() {
    auto folder = load(QString::fromStdString(test::sampleAvatarPath()));
    QVERIFY2(folder.ok(), folder.ok() ? "" : folder.error().message.c_str());
    auto packed = load(package_);
    QVERIFY2(packed.ok(), packed.ok() ? "" : packed.error().message.c_str());
    QVERIFY2(QString::fromStdString(packed->description.string()).startsWith(package_), "the description is read from the package");
    QCOMPARE(packed->vertexCount(), folder->vertexCount());
    QCOMPARE(packed->materials.size(), folder->materials.size());
    auto folderFace = face::loadFaceModel(*folder);
    auto packedFace = face::loadFaceModel(*packed);
    QVERIFY(folderFace.ok() && packedFace.ok());
    QVERIFY2(QString::fromStdString(packedFace->layout.file.string()).startsWith(package_), "the muscles come from the package");

    auto database = motiondb::Database::open(db_.toStdString());
    QVERIFY(database.ok());
    auto library = motiondb::DatabaseUnitLibrary::load(*database);
    QVERIFY(library.ok());
    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine.ok());
    const QString script = dir_.filePath("script.xml");
    QFile file(script);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("<script version=\"1\"><sentence><gesture function=\"greeting\">Hello</gesture> there, please take "
               "<gesture function=\"offer\">this</gesture> form.</sentence></script>");
    file.close();
    // Each avatar through the pipeline: the package's phoneme maps and rules give the same schedule.
    const auto schedule = [&](const model::Avatar& avatar) -> std::optional<pipeline::Job> {
      pipeline::ScheduleRequest request;
      request.script = script.toStdString();
      auto scheduler = pipeline::Scheduler::create(avatar, **engine, request);
      if (!scheduler) return std::nullopt;
      auto job = (*scheduler)->wait();
      if (!job) return std::nullopt;
      return std::move(*job);
    };
    auto folderJob = schedule(*folder), packedJob = schedule(*packed);
    QVERIFY(folderJob && packedJob);
    // espeak-ng's timings vary a little from one synthesis to the next (its first in a process
    // pauses shorter at a comma), so the schedules agree in what they say, not to the sample.
    const auto& fs = *folderJob->schedule;
    const auto& ps = *packedJob->schedule;
    QCOMPARE(ps.visemes.size(), fs.visemes.size());
    for (std::size_t i = 0; i < fs.visemes.size(); ++i) QCOMPARE(ps.visemes[i].viseme, fs.visemes[i].viseme);
    QCOMPARE(ps.words.size(), fs.words.size());
    QCOMPARE(ps.gestures.size(), fs.gestures.size());

    // The avatars compared on one schedule.
    player::PerformancePlayer a(*folder, &*folderFace, fs, {.audioDuration = folderJob->audio->duration()});
    player::PerformancePlayer b(*packed, &*packedFace, fs, {.audioDuration = folderJob->audio->duration()});
    QVERIFY(a.realiseGestures(**library).ok() && b.realiseGestures(**library).ok());
    QCOMPARE(b.bodyLanguage()->splice.units.size(), std::size_t(2));
    model::AvatarFrame fa = model::restFrame(*folder), fb = model::restFrame(*packed);
    double worst = 0.0;
    std::size_t frames = 0;
    for (double t = a.begin(); t <= a.end(); t += 0.1, ++frames) {
      a.evaluate(t, fa);
      b.evaluate(t, fb);
      for (std::size_t m = 0; m < fa.meshes.size(); ++m)
        for (std::size_t v = 0; v < fa.meshes[m].positions.size(); ++v)
          worst = std::max(worst, double(glm::distance(fa.meshes[m].positions[v], fb.meshes[m].positions[v])));
    }
    qInfo("%zu frames: the package's within %.3g m of the folder's", frames, worst);
    QVERIFY(frames > 20);
    QVERIFY2(worst <= 1e-6, qPrintable(QString("the package strays %1 m").arg(worst)));
  }

  // With nothing but the package, `say` gestures from the database it carries.
  void thePackagesMotionDatabaseGivesTheGestures() {
    const auto run = test::runAvatara({"say", "--avatar", package_, "--text", "Hello, and welcome! Here is the form you need.", "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonArray gestures = QJsonDocument::fromJson(run.out).object()["gestures"].toArray();
    QVERIFY(!gestures.isEmpty());
    QCOMPARE(gestures[0].toObject()["function"].toString(), QString("greeting"));
    QVERIFY2(gestures[0].toObject().contains("unit"), "the greeting is spliced from a unit of the packaged database");
  }

  // A package is read-only: a command that would write into the description says so.
  void writingIntoAPackageIsRefusedClearly() {
    const QByteArray before = [&] {
      QFile f(package_);
      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }();
    const auto run = test::runAvatara({"rig", "--avatar", package_, "--refit"});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("read-only") && run.err.contains("avatara unpack"), run.err.constData());
    QFile after(package_);
    QVERIFY(after.open(QIODevice::ReadOnly));
    QVERIFY(after.readAll() == before);
  }

  void unpackingGivesAnEditableFolderThatPacksTheSame() {
    const QString folder = dir_.filePath("unpacked");
    auto run = test::runAvatara({"unpack", package_, "--out", folder});
    QVERIFY2(run.code == 0, run.err.constData());
    QVERIFY(QFileInfo::exists(folder + "/avatar.xml") && QFileInfo::exists(folder + "/face/muscles.xml"));
    QVERIFY(QFileInfo::exists(folder + "/meshes/human.amesh") && QFileInfo::exists(folder + "/motion/gestures.db"));
    auto unpacked = load(folder + "/avatar.xml");
    QVERIFY2(unpacked.ok(), unpacked.ok() ? "" : unpacked.error().message.c_str());
    auto packed = load(package_);
    QVERIFY(packed.ok());
    QCOMPARE(unpacked->vertexCount(), packed->vertexCount());
    QCOMPARE(unpacked->meshAt(0)->mesh.positions, packed->meshAt(0)->mesh.positions);
    // Packed again, the same contents.
    const QString again = dir_.filePath("again.avatara");
    run = test::runAvatara({"export", "--avatar", folder + "/avatar.xml", "--out", again, "--motion-db", folder + "/motion/gestures.db"});
    QVERIFY2(run.code == 0, run.err.constData());
    auto first = package::readPackageInfo(package_.toStdString()), second = package::readPackageInfo(again.toStdString());
    QVERIFY(first.ok() && second.ok());
    QCOMPARE(second->entries.size(), first->entries.size());
    for (std::size_t i = 0; i < first->entries.size(); ++i) {
      QCOMPARE(second->entries[i].path, first->entries[i].path);
      if (first->entries[i].kind != "motion-db") QCOMPARE(second->entries[i].hash, first->entries[i].hash);
    }
    // An unpack never writes over an avatar already there.
    run = test::runAvatara({"unpack", package_, "--out", folder});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("not empty"), run.err.constData());
  }

  void badPackagesAreRefusedWithClearMessages() {
    const auto refused = [&](const QString& file, const QString& expected) {
      const auto run = test::runAvatara({"info", "--avatar", file});
      QVERIFY2(run.code == 1, qPrintable(file + ": exit " + QString::number(run.code)));
      QVERIFY2(run.err.contains(file.toUtf8()) && run.err.contains(expected.toUtf8()), run.err.constData());
    };
    const auto copy = [&](const QString& name) {
      const QString file = dir_.filePath(name);
      QFile::remove(file);
      QFile::copy(package_, file);
      QFile(file).setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
      return file;
    };
    // From a newer Avatara.
    QString file = copy("future.avatara");
    forge(file, "PRAGMA user_version = 99");
    refused(file, "newer Avatara");
    // Another program's SQLite file (the motion database is one).
    file = dir_.filePath("foreign.avatara");
    QFile::copy(db_, file);
    refused(file, "not an Avatara package");
    // Not SQLite at all.
    file = dir_.filePath("text.avatara");
    QFile text(file);
    QVERIFY(text.open(QIODevice::WriteOnly));
    text.write("<avatar/>");
    text.close();
    refused(file, "not an Avatara package");
    // Truncated: the first half of the bytes.
    file = copy("truncated.avatara");
    QVERIFY(QFile::resize(file, QFileInfo(package_).size() / 2));
    refused(file, "damaged");
    // A content changed behind its hash.
    file = copy("altered.avatara");
    forge(file, "UPDATE contents SET data = CAST('<x/>' AS BLOB), bytes = 4 WHERE hash = (SELECT hash FROM entries WHERE path = 'face/visemes.xml')");
    refused(file, "face/visemes.xml");
    // Entries named outside the package.
    for (const char* outside : {"../evil.xml", "/etc/evil.xml", "face/../../evil.xml"}) {
      file = copy("outside.avatara");
      forge(file, std::string("INSERT INTO entries(path, kind, hash) SELECT '") + outside + "', 'face', hash FROM entries WHERE path = 'face/visemes.xml'");
      refused(file, "outside the package");
    }
    // A description naming a file outside it, by a relative or an absolute path.
    for (const char* outside : {"../../speech/phonemes_en.xml", "/usr/share/avatara/phonemes_en.xml"}) {
      file = copy("escaping.avatara");
      std::string description;
      {
        auto db = motiondb::Connection::open(file.toStdString(), motiondb::Connection::Mode::ReadOnly);
        QVERIFY(db.ok());
        auto row = db->prepare("SELECT c.data FROM entries e JOIN contents c ON c.hash = e.hash WHERE e.path = 'avatar.xml'");
        QVERIFY(row.ok() && *row->step());
        const auto blob = row->blob(0);
        description.assign(reinterpret_cast<const char*>(blob.data()), blob.size());
      }
      const std::string from = "shared/phonemes_en.xml";
      QVERIFY(description.find(from) != std::string::npos);
      description.replace(description.find(from), from.size(), outside);
      const std::string hash = hashOf(description);
      forge(file, "INSERT INTO contents(hash, bytes, data) VALUES ('" + hash + "', " + std::to_string(description.size()) + ", CAST(X'" +
                      QByteArray::fromStdString(description).toHex().toStdString() + "' AS BLOB))");
      forge(file, "UPDATE entries SET hash = '" + hash + "' WHERE path = 'avatar.xml'");
      refused(file, "outside the package");
    }
  }

  // Avatara's own mesh file read back whole, and cut or corrupted anywhere refused by name.
  void aDamagedMeshFileIsAnErrorNotACrash() {
    const QString folder = dir_.filePath("meshes");
    QVERIFY(QDir().mkpath(folder));
    const auto run = test::runAvatara({"unpack", package_, "--out", folder});
    QVERIFY2(run.code == 0, run.err.constData());
    QFile file(folder + "/meshes/teeth.amesh");
    QVERIFY(file.open(QIODevice::ReadOnly));
    const std::string bytes = file.readAll().toStdString();
    auto whole = io::decodeNativeScene(bytes, "teeth.amesh");
    QVERIFY2(whole.ok(), whole.ok() ? "" : whole.error().message.c_str());
    QCOMPARE(whole->meshes.size(), std::size_t(2));  // teeth_upper, teeth_lower
    for (std::size_t cut = 0; cut < bytes.size(); cut += std::max<std::size_t>(1, bytes.size() / 97)) {
      auto damaged = io::decodeNativeScene(bytes.substr(0, cut), "teeth.amesh");
      QVERIFY2(!damaged.ok(), qPrintable(QString("cut at %1 read as whole").arg(cut)));
      QVERIFY(QString::fromStdString(damaged.error().message).contains("teeth.amesh"));
    }
    // A count that promises more than the file holds; a triangle naming a vertex it lacks.
    std::string huge = bytes;
    const std::uint32_t many = 0xfffffff0u;
    std::memcpy(huge.data() + 12, &many, 4);
    QVERIFY(!io::decodeNativeScene(huge, "teeth.amesh").ok());
    std::string wrong = bytes;
    for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; ++i) wrong[i] = char(0xff);
    auto corrupt = io::decodeNativeScene(wrong, "teeth.amesh");
    if (corrupt.ok()) QVERIFY(geometry::validate(corrupt->meshes[0].mesh).empty() && geometry::validate(corrupt->meshes[1].mesh).empty());
  }

  // A material's own texture file travels in the package, and is read from it.
  void aTextureTheDescriptionNamesIsPacked() {
    const QString folder = dir_.filePath("textured");
    auto copied = model::copyDescription(test::sampleAvatarPath(), (folder + "/avatar.xml").toStdString(), DataSearchPath::fromEnvironment());
    QVERIFY2(copied.ok(), copied.ok() ? "" : copied.error().message.c_str());
    QImage stripes(8, 8, QImage::Format_RGB32);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) stripes.setPixel(x, y, y % 2 ? qRgb(200, 40, 40) : qRgb(240, 240, 240));
    QVERIFY(stripes.save(folder + "/stripes.png"));
    QFile description(folder + "/avatar.xml");
    QVERIFY(description.open(QIODevice::ReadOnly));
    QByteArray text = description.readAll();
    description.close();
    text.replace("<material id=\"shirt\"", "<material id=\"shirt\" texture=\"stripes.png\"");
    QVERIFY(description.open(QIODevice::WriteOnly | QIODevice::Truncate));
    description.write(text);
    description.close();
    const QString packed = dir_.filePath("textured.avatara");
    const auto run = test::runAvatara({"export", "--avatar", folder + "/avatar.xml", "--out", packed, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    QVERIFY(run.out.contains("\"stripes.png\"") && run.out.contains("\"texture\""));
    QVERIFY(QFile::remove(folder + "/stripes.png"));  // only the package has it now
    auto avatar = load(packed);
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    const model::Material* shirt = avatar->findMaterial("shirt");
    QVERIFY(shirt && QString::fromStdString(shirt->diffuseMap.file.string()).startsWith(packed));
    auto bytes = readFileBounded(shirt->diffuseMap.file, 1 << 20, "a texture");
    QVERIFY(bytes.ok());
    QImage read;
    QVERIFY(read.loadFromData(reinterpret_cast<const uchar*>(bytes->data()), int(bytes->size())));
    QCOMPARE(read.pixel(0, 1), qRgb(200, 40, 40));
  }

  void aKilledExportLeavesNoHalfPackage() {
    const QString out = dir_.filePath("killed.avatara");
    for (int delay : {50, 150, 300}) {
      QFile::remove(out);
      QProcess export_;
      export_.start(AVATARA_BINARY, {"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--motion-db", db_, "--out", out});
      QVERIFY(export_.waitForStarted());
      QThread::msleep(delay);
      ::kill(pid_t(export_.processId()), SIGKILL);
      export_.waitForFinished();
      // Either nothing at the name, or the whole package.
      if (QFileInfo::exists(out)) QVERIFY2(package::readPackageInfo(out.toStdString()).ok(), "a half package under the final name");
    }
    // Nor does a failed one, under any name: a motion database that is not there.
    QFile::remove(out);
    const QStringList before = QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden);
    const auto run = test::runAvatara({"export", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--motion-db",
                                       dir_.filePath("none.db"), "--out", out});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("none.db"), run.err.constData());
    QVERIFY(!QFileInfo::exists(out));
    QCOMPARE(QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden), before);
  }
};

QTEST_GUILESS_MAIN(TestPackage)
#include "test_package.moc"
