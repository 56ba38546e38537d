// Annotation work as an editor and a gesture researcher rely on it: an edit of a clip's units
// undone and redone exactly, a stale view refused rather than merged, another program's writes
// noticed, and a clip's annotations sent to ELAN and back — also from files ELAN itself wrote.
#include <QtTest>

#include <fstream>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "cli_support.h"
#include "fixtures/motion_database.h"
#include "motiondb/elan.h"
#include "runtime/core/xml_file.h"

using namespace avatara;
using motiondb::ClipUnits;
using motiondb::Database;

namespace {

std::string describe(const Status& s) { return s ? std::string() : s.error().message; }

// Clip 1 (CMU 01_01) with its first unit split in two and annotated, as an annotator would.
ClipUnits annotateFirstUnits(Database& db) {
  auto edit = db.editClip(1, [&]() -> Status {
    AVATARA_TRY(units, db.units(1ll));
    const auto& first = units.front();
    AVATARA_TRY(second, db.split(first.id, (first.first + first.last) / 2));
    const float length = float((first.first + first.last) / 2 - first.first) / db.framesPerSecond();
    AVATARA_CHECK(db.annotate(first.id, "greeting", 0.5f, "anna", "a wave, über the shoulder",
                              {{"start", 0.0f}, {"strokeStart", length * 0.3f}, {"stroke", length * 0.5f}, {"end", length}}));
    AVATARA_CHECK(db.annotate(first.id, "welcome", 1.0f, "ben", ""));
    AVATARA_CHECK(db.annotate(second, "emphasis-beat", 1.0f, "anna", ""));
    return success();
  });
  if (!edit) qFatal("%s", edit.error().message.c_str());
  return edit->after;
}

void writeText(const QString& file, const char* text) { std::ofstream(file.toStdString()) << text; }

}  // namespace

class TestAnnotationExchange : public QObject {
  Q_OBJECT

 private slots:
  void anEditIsUndoneAndRedoneExactly() {
    QTemporaryDir dir;
    Database db = test::makeDatabase(dir.filePath("m.db"));
    test::importCapture(db, "BVH/01_01.bvh");
    auto before = db.clipUnits(1);
    QVERIFY(before.ok());
    const ClipUnits after = annotateFirstUnits(db);
    QCOMPARE(after.units.size(), before->units.size() + 1);
    QCOMPARE(after.units.front().annotations.size(), std::size_t(2));
    // Undo: the clip as it was, the new unit and every annotation gone.
    auto undone = db.replaceClipUnits(after, *before);
    QVERIFY2(undone.ok(), describe(undone).c_str());
    QVERIFY(*db.clipUnits(1) == *before);
    QCOMPARE(test::count(db, "annotations"), 0ll);
    // Redo: the same ids, annotation times and sync points as the first time.
    auto redone = db.replaceClipUnits(*before, after);
    QVERIFY2(redone.ok(), describe(redone).c_str());
    QVERIFY(*db.clipUnits(1) == after);
    QVERIFY(db.check()->problems.empty());
  }

  void aStaleViewIsRefusedAndTheOtherWriteKept() {
    QTemporaryDir dir;
    const QString file = dir.filePath("m.db");
    {
      Database setup = test::makeDatabase(file);
      test::importCapture(setup, "BVH/01_01.bvh");
    }
    auto editor = Database::open(file.toStdString());
    auto shell = Database::open(file.toStdString());
    QVERIFY(editor.ok() && shell.ok());
    auto seen = editor->clipUnits(1);
    auto version = editor->connection().dataVersion();
    QVERIFY(seen.ok() && version.ok());
    const long long unit = seen->units.front().id;
    // Another program annotates the unit; the editor's connection notices.
    QVERIFY(shell->annotate(unit, "greeting", 1.0f, "shell", "").ok());
    QVERIFY(*editor->connection().dataVersion() != *version);
    // The editor, still acting on what it saw, is refused; the shell's annotation stays.
    auto stale = editor->editClip(1, [&]() -> Status {
      AVATARA_CHECK(editor->annotate(unit, "farewell", 1.0f, "editor", ""));
      return success();
    }, &*seen);
    QVERIFY(!stale.ok());
    QVERIFY2(stale.error().message.find("another program") != std::string::npos, stale.error().message.c_str());
    QVERIFY(!editor->replaceClipUnits(*seen, *seen).ok());
    auto now = shell->clipUnits(1);
    QCOMPARE(now->units.front().annotations.size(), std::size_t(1));
    QCOMPARE(now->units.front().annotations.front().annotator, std::string("shell"));
    // Its own commits do not look like someone else's.
    const long long mine = *editor->connection().dataVersion();
    QVERIFY(editor->annotate(unit, "farewell", 1.0f, "editor", "").ok());
    QCOMPARE(*editor->connection().dataVersion(), mine);
  }

  void aNestedTransactionRollsBackOnlyItsOwnWork() {
    QTemporaryDir dir;
    Database db = test::makeDatabase(dir.filePath("m.db"));
    {
      auto outer = motiondb::Transaction::begin(db.connection());
      QVERIFY(outer.ok());
      QVERIFY(db.addFunction("kept", "beat", "").ok());  // commits a savepoint inside the outer one
      {
        auto inner = motiondb::Transaction::begin(db.connection());
        QVERIFY(inner.ok());
        QVERIFY(db.addFunction("dropped", "beat", "").ok());
      }  // not committed: rolled back to its savepoint
      QVERIFY(db.connection().inTransaction());
      QVERIFY(outer->commit().ok());
    }
    QVERIFY(!db.connection().inTransaction());
    auto functions = db.functions();
    const auto has = [&](const char* name) {
      return std::any_of(functions->begin(), functions->end(), [&](const auto& f) { return f.name == name; });
    };
    QVERIFY(has("kept"));
    QVERIFY(!has("dropped"));
    // An edit that fails half-way leaves the clip as it was.
    test::importCapture(db, "BVH/01_01.bvh");
    const auto before = *db.clipUnits(1);
    auto failed = db.editClip(1, [&]() -> Status {
      AVATARA_CHECK(db.split(before.units.front().id, before.units.front().first + 5));
      AVATARA_CHECK(db.annotate(before.units.front().id, "no-such-function", 1.0f, "", ""));
      return success();
    });
    QVERIFY(!failed.ok());
    QVERIFY(*db.clipUnits(1) == before);
  }

  void anEafRoundTripsIntoAFreshDatabase() {
    QTemporaryDir dir;
    Database db = test::makeDatabase(dir.filePath("a.db"));
    test::importCapture(db, "BVH/01_01.bvh");
    const ClipUnits annotated = annotateFirstUnits(db);
    const QString eaf = dir.filePath("01_01.eaf");
    auto exported = motiondb::exportEaf(db, 1, eaf.toStdString());
    QVERIFY2(exported.ok(), exported.ok() ? "" : exported.error().message.c_str());
    QCOMPARE(exported->annotations, std::size_t(3));

    // As ELAN expects it: integer milliseconds in time slots with unique ids, the taxonomy as
    // the function tier's controlled vocabulary.
    auto xml = XmlFile::load(eaf.toStdString());
    QVERIFY(xml.ok());
    QSet<QString> ids;
    for (const auto& slot : xml->root().child("TIME_ORDER").children("TIME_SLOT")) {
      ids.insert(slot.attribute("TIME_SLOT_ID").as_string());
      bool whole = false;
      QString(slot.attribute("TIME_VALUE").as_string()).toLongLong(&whole);
      QVERIFY(whole);
    }
    QCOMPARE(qsizetype(ids.size()), qsizetype(xml->root().child("TIME_ORDER").select_nodes("TIME_SLOT").size()));
    QVERIFY(xml->root().select_node("//CONTROLLED_VOCABULARY[@CV_ID='functions']/CV_ENTRY_ML/CVE_VALUE[text()='greeting']"));
    QVERIFY(xml->root().select_node("//LINGUISTIC_TYPE[@LINGUISTIC_TYPE_ID='function'][@CONTROLLED_VOCABULARY_REF='functions']"));

    // The same capture in another database takes the annotations back, found by its content.
    Database fresh = test::makeDatabase(dir.filePath("b.db"));
    test::importCapture(fresh, "BVH/01_01.bvh");
    auto imported = motiondb::importEaf(fresh, eaf.toStdString());
    QVERIFY2(imported.ok(), imported.ok() ? "" : imported.error().message.c_str());
    QVERIFY(imported->warnings.empty());
    const ClipUnits back = *fresh.clipUnits(1);
    QCOMPARE(back.units.size(), annotated.units.size());
    for (std::size_t i = 0; i < back.units.size(); ++i) {
      const auto &a = annotated.units[i], &b = back.units[i];
      QCOMPARE(b.first, a.first);
      QCOMPARE(b.last, a.last);
      QCOMPARE(b.kind, a.kind);
      QCOMPARE(b.annotations.size(), a.annotations.size());
      for (std::size_t k = 0; k < a.annotations.size(); ++k) {
        QCOMPARE(b.annotations[k].function, a.annotations[k].function);
        QCOMPARE(b.annotations[k].annotator, a.annotations[k].annotator);
        QCOMPARE(b.annotations[k].note, a.annotations[k].note);
        QCOMPARE(b.annotations[k].intensity, a.annotations[k].intensity);
      }
      QCOMPARE(b.phases.size(), a.phases.size());
      for (const auto& [name, frame] : a.phases) {
        QVERIFY2(b.phases.count(name), name.c_str());
        QVERIFY2(std::abs(b.phases.at(name) - frame) <= 0.5f * fresh.framesPerSecond() / 1000.0f, name.c_str());  // half a ms
      }
    }
    QVERIFY(fresh.check()->problems.empty());
  }

  void anEafAsElanWritesItImports() {
    // tests/fixtures/elan_coded.eaf is written the way ELAN writes files: slots inside a chain
    // without values, tier names of the coder's choosing, a comment in a symbolic-association
    // child tier, a tier Avatara does not read.
    QTemporaryDir dir;
    Database db = test::makeDatabase(dir.filePath("m.db"));
    test::importCapture(db, "BVH/01_01.bvh");
    const QString eaf = QString::fromStdString(test::sourcePath("tests/fixtures/elan_coded.eaf"));
    auto imported = motiondb::importEaf(db, eaf.toStdString(), 1);
    QVERIFY2(imported.ok(), imported.ok() ? "" : imported.error().message.c_str());
    QCOMPARE(imported->warnings.size(), std::size_t(1));
    QVERIFY(imported->warnings.front().find("Gloss") != std::string::npos);
    const ClipUnits units = *db.clipUnits(1);
    QCOMPARE(units.units.size(), std::size_t(2));  // from the function tier: no unit tier
    const auto& wave = units.units.front();
    const float fps = db.framesPerSecond();
    QCOMPARE(wave.first, std::size_t(std::lround(0.2 * fps)));
    QCOMPARE(wave.last, std::size_t(std::lround(1.8 * fps)));
    QCOMPARE(wave.kind, std::string("gesture"));
    QCOMPARE(wave.annotations.front().function, std::string("greeting"));
    QCOMPARE(wave.annotations.front().annotator, std::string("anna"));
    QCOMPARE(wave.annotations.front().note, std::string("big wave"));
    // The three unaligned slots share 200..1800 ms evenly: 600, 1000, 1400.
    QCOMPARE(wave.phases.at("start"), 0.2f * fps);
    QCOMPARE(wave.phases.at("strokeStart"), 0.6f * fps);
    QCOMPARE(wave.phases.at("stroke"), 0.6f * fps);
    QCOMPARE(wave.phases.at("strokeEnd"), 1.0f * fps);
    QCOMPARE(wave.phases.at("relax"), 1.4f * fps);  // the hold after the stroke ends there
    QCOMPARE(wave.phases.at("end"), 1.8f * fps);
    QCOMPARE(units.units.back().annotations.front().function, std::string("stop"));
    QVERIFY(db.check()->problems.empty());
  }

  void aBadEafWritesNothing() {
    QTemporaryDir dir;
    Database db = test::makeDatabase(dir.filePath("m.db"));
    test::importCapture(db, "BVH/01_01.bvh");
    const ClipUnits before = *db.clipUnits(1);
    const QString bad = QString::fromStdString(test::sourcePath("tests/fixtures/elan_unknown_function.eaf"));
    auto refused = motiondb::importEaf(db, bad.toStdString(), 1);
    QVERIFY(!refused.ok());
    const std::string& why = refused.error().message;
    QVERIFY2(why.find("elan_unknown_function.eaf:5") != std::string::npos && why.find("'salute'") != std::string::npos &&
                 why.find("greeting") != std::string::npos,
             why.c_str());
    QVERIFY(*db.clipUnits(1) == before);
    // Not naming a clip, and not ELAN at all.
    QVERIFY(!motiondb::importEaf(db, bad.toStdString()).ok());
    const QString eaf = dir.filePath("foreign.eaf");
    writeText(eaf, "<avatar/>");
    auto foreign = motiondb::importEaf(db, eaf.toStdString(), 1);
    QVERIFY(!foreign.ok() && foreign.error().message.find("not an ELAN file") != std::string::npos);
    QVERIFY(*db.clipUnits(1) == before);
  }

  void theCommandLineExportsAndImports() {
    QTemporaryDir dir;
    const QString a = dir.filePath("a.db"), b = dir.filePath("b.db"), eaf = dir.filePath("wave.eaf");
    const QString avatar = QString::fromStdString(test::sampleAvatarPath());
    const QString wave = QString::fromStdString(test::sourcePath("samples/motions/wave.xml"));
    for (const QString& db : {a, b}) {
      QCOMPARE(test::runAvatara({"db", "init", db, "--avatar", avatar}).code, 0);
      QCOMPARE(test::runAvatara({"db", "import", db, wave}).code, 0);
    }
    auto run = test::runAvatara({"db", "export-eaf", a, "--clip", "1", "--out", eaf, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    QCOMPARE(QJsonDocument::fromJson(run.out).object()["syncPoints"].toInt(), 7);
    // b's wave was imported with its authored annotation; clear it, then take a's back.
    {
      auto db = Database::open(b.toStdString());
      auto units = db->clipUnits(1);
      ClipUnits bare = *units;
      for (auto& u : bare.units) u.annotations.clear(), u.phases.clear(), u.kind = "segment";
      QVERIFY(db->replaceClipUnits(*units, bare).ok());
    }
    run = test::runAvatara({"db", "import-eaf", b, eaf, "--json"});
    QVERIFY2(run.code == 0, run.err.constData());
    run = test::runAvatara({"db", "query", b, "--function", "greeting", "--json"});
    const QJsonArray units = QJsonDocument::fromJson(run.out).object()["units"].toArray();
    QCOMPARE(units.size(), 1);
    QVERIFY(std::abs(units[0].toObject()["phases"].toObject()["stroke"].toDouble() - 0.62) < 1e-4);
    run = test::runAvatara({"db", "import-eaf", b, dir.filePath("missing.eaf")});
    QCOMPARE(run.code, 1);
    QVERIFY(run.err.contains("missing.eaf"));
    QCOMPARE(test::runAvatara({"db", "export-eaf", a, "--out", eaf}).code, 2);
  }
};

QTEST_GUILESS_MAIN(TestAnnotationExchange)
#include "test_annotation_exchange.moc"
