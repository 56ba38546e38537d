// Annotating body language in the editor as an annotator does — clips imported into a fresh
// unit database, a unit split at the playhead with the S key, annotated by typing its function,
// its stroke dragged on the timeline — checked from outside by `avatara db query` in another
// process; undone; a shell's annotation appearing while the editor is open, and a stale edit
// refused rather than merged; ELAN files out and back; the clip played on the avatar in step
// with the playhead; a database failing its check opened read-only; a killed import leaving the
// database whole.
#include <QtTest>

#include <QProgressDialog>

#include <csignal>
#include <fstream>
#include <sstream>

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTableWidget>
#include <QUndoStack>

#include <glm/geometric.hpp>

#include "cli_support.h"
#include "editor/annotation/annotation_timeline.h"
#include "editor/annotation/clip_table_model.h"
#include "editor/annotation/unit_table_model.h"
#include "editor/application.h"
#include "editor/document/motion_document.h"
#include "editor/main_window.h"
#include "editor/panels/annotation_panel.h"
#include "editor/panels/clips_panel.h"
#include "editor/panels/transitions_panel.h"
#include "editor/viewport/viewport.h"
#include "motiondb/elan.h"
#include "test_support.h"

using namespace avatara;
using editor::AnnotationTimeline;
using editor::MainWindow;
namespace fs = std::filesystem;

namespace {

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

QStringList sampleGestures() {
  QStringList files;
  for (const auto& entry : fs::directory_iterator(test::sourcePath("samples/motions")))
    if (entry.path().extension() == ".xml") files << q(entry.path());
  files.sort();
  return files;
}

// 01_01's motion played `times` over: an import long enough to be killed in.
fs::path longCapture(const QString& folder, int times) {
  std::ifstream in(test::dataFile("BVH/01_01.bvh"));
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  const std::size_t motion = text.find("MOTION");
  const std::size_t frameTime = text.find("Frame Time:", motion);
  const std::size_t data = text.find('\n', frameTime) + 1;
  const std::string frames = text.substr(data);
  const long count = std::count(frames.begin(), frames.end(), '\n');
  const fs::path file = (folder + QStringLiteral("/long.bvh")).toStdString();
  std::ofstream out(file);
  out << text.substr(0, motion) << "MOTION\nFrames: " << count * times << "\n" << text.substr(frameTime, data - frameTime);
  for (int i = 0; i < times; ++i) out << frames;
  return file;
}

QJsonObject queryJson(const QString& db, const QString& function) {
  const auto run = test::runAvatara({"db", "query", db, "--function", function, "--json"});
  if (run.code != 0) qWarning("%s", run.err.constData());
  return QJsonDocument::fromJson(run.out).object();
}

// The units `avatara db query` finds performing `function` in one clip.
QJsonArray queryUnits(const QString& db, const QString& function, long long clip) {
  QJsonArray out;
  for (const auto& u : queryJson(db, function)["units"].toArray())
    if (u.toObject()["clip"].toInteger() == clip) out.append(u);
  return out;
}

QPoint at(AnnotationTimeline* t, double frame, AnnotationTimeline::Tier tier) {
  return QPoint(int(std::lround(t->xOf(frame))), t->tierRect(tier).center().y());
}

}  // namespace

class TestEditorAnnotation : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QString db_;
  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<QAbstractItemModelTester> clipTester_, unitTester_;

  editor::MotionDocument* motion() { return window_->motionDocument(); }
  editor::AnnotationPanel* panel() { return window_->annotationPanel(); }
  AnnotationTimeline* timeline() { return panel()->timeline(); }
  long long captureClip() {
    for (const auto& c : motion()->clips())
      if (c.name.find("01_01") != std::string::npos) return c.id;
    return 0;
  }

 private slots:
  void initTestCase() {
    window_ = std::make_unique<MainWindow>(editor::EditorOptions{600});
    window_->resize(1400, 900);
    window_->show();
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openFile(q(test::sampleAvatarPath())));
    db_ = dir_.filePath(QStringLiteral("units.db"));
    QVERIFY(window_->newMotionDatabase(db_));
    QVERIFY(motion());
    clipTester_ = std::make_unique<QAbstractItemModelTester>(window_->clipsPanel()->clipModel());
    unitTester_ = std::make_unique<QAbstractItemModelTester>(window_->clipsPanel()->unitModel());
  }

  void importsTheSampleGesturesAndACapture() {
    QStringList files = sampleGestures();
    files << q(test::dataFile("BVH/01_01.bvh"));
    QVERIFY(window_->clipsPanel()->importFiles(files));
    QCOMPARE(motion()->clips().size(), std::size_t(files.size()));
    QCOMPARE(window_->clipsPanel()->clipModel()->rowCount(), int(files.size()));
    // Found by the browser's filter, on any column.
    QTest::keyClicks(window_->clipsPanel()->filter(), QStringLiteral("wave"));
    QCOMPARE(window_->clipsPanel()->clipView()->model()->rowCount(), 1);
    window_->clipsPanel()->filter()->clear();
    const auto run = test::runAvatara({"db", "check", db_, "--json"});
    QCOMPARE(run.code, 0);
    QCOMPARE(QJsonDocument::fromJson(run.out).object()["clips"].toInt(), int(files.size()));
    // Importing the same files again changes nothing (their content is already there).
    QVERIFY(window_->clipsPanel()->importFiles(files));
    QCOMPARE(motion()->clips().size(), std::size_t(files.size()));
  }

  void aUnitIsSplitAnnotatedAndItsStrokeDragged() {
    const long long clip = captureClip();
    QVERIFY(clip);
    window_->clipsPanel()->chooseClip(clip);
    QCOMPARE(panel()->clip(), clip);
    const auto& before = *motion()->units(clip);
    const std::size_t unitsBefore = before.units.size();
    const motiondb::UnitRow first = before.units.front();
    QVERIFY(first.last - first.first > 20);
    timeline()->setFocus();
    // Scrub to the middle of the first unit, press S.
    const double middle = double(first.first + first.last) / 2.0;
    QTest::mouseClick(timeline(), Qt::LeftButton, {}, at(timeline(), middle, AnnotationTimeline::Tier::Ruler));
    const double cut = panel()->playhead();
    QVERIFY(std::abs(cut - middle) <= 1.0);
    QTest::keyClick(timeline(), Qt::Key_S);
    QCOMPARE(motion()->units(clip)->units.size(), unitsBefore + 1);
    const motiondb::UnitRow second = motion()->units(clip)->units[1];
    QCOMPARE(second.first, std::size_t(cut));
    // Select the new unit on the timeline and annotate it by typing its function.
    QTest::mouseClick(timeline(), Qt::LeftButton, {}, at(timeline(), double(second.first + second.last) / 2.0, AnnotationTimeline::Tier::Units));
    QCOMPARE(panel()->selectedUnit(), second.id);
    QComboBox* function = panel()->functionBox();
    function->lineEdit()->selectAll();
    QTest::keyClicks(function->lineEdit(), QStringLiteral("greeting"));
    QTest::keyClick(function->lineEdit(), Qt::Key_Return);
    const motiondb::UnitRow* annotated = &motion()->units(clip)->units[1];
    QCOMPARE(annotated->annotations.size(), std::size_t(1));
    QVERIFY2(annotated->phases.count("stroke"), "the database estimates the sync points of a first annotation");
    QVERIFY2(annotated->estimated.count("stroke"), "estimates are ghosts until accepted");
    // Drag the stroke half a second later (or as far as its neighbours allow).
    const double stroke = annotated->phases.at("stroke");
    const double target = std::min(stroke + 6.0, annotated->phases.count("strokeEnd") ? double(annotated->phases.at("strokeEnd")) : double(second.last));
    timeline()->setFocus();
    QTest::mousePress(timeline(), Qt::LeftButton, {}, at(timeline(), stroke, AnnotationTimeline::Tier::Sync));
    QTest::mouseMove(timeline(), at(timeline(), (stroke + target) / 2, AnnotationTimeline::Tier::Sync));
    QTest::mouseMove(timeline(), at(timeline(), target, AnnotationTimeline::Tier::Sync));
    QTest::mouseRelease(timeline(), Qt::LeftButton, {}, at(timeline(), target, AnnotationTimeline::Tier::Sync));
    annotated = &motion()->units(clip)->units[1];
    const double moved = annotated->phases.at("stroke");
    QVERIFY2(std::abs(moved - target) < 0.6 && moved > stroke, qPrintable(QStringLiteral("%1 → %2 (wanted %3)").arg(stroke).arg(moved).arg(target)));
    QVERIFY(!annotated->estimated.count("stroke"));  // moved by hand: accepted
    QVERIFY(!annotated->estimated.empty());

    // Another process sees exactly that: one greeting, on the new unit, with the dragged stroke.
    const float fps = motion()->database().framesPerSecond();
    const QJsonArray units = queryUnits(db_, QStringLiteral("greeting"), clip);
    QCOMPARE(units.size(), 1);
    QCOMPARE(units[0].toObject()["id"].toInteger(), second.id);
    QCOMPARE(units[0].toObject()["first"].toInteger(), qint64(second.first));
    QVERIFY(std::abs(units[0].toObject()["phases"].toObject()["stroke"].toDouble() - (moved - double(second.first)) / fps) < 1e-4);
    QCOMPARE(units[0].toObject()["annotations"].toArray().size(), 1);
    QVERIFY(!units[0].toObject()["estimated"].toArray().contains(QStringLiteral("stroke")));

    // Undone, step by step, to the clip as it was.
    QUndoStack* undo = motion()->undoStack();
    QCOMPARE(undo->count(), 3);
    QTest::keyClick(timeline(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), 2);
    undo->undo();
    undo->undo();
    QCOMPARE(motion()->units(clip)->units.size(), unitsBefore);
    QCOMPARE(queryUnits(db_, QStringLiteral("greeting"), clip).size(), 0);
    QVERIFY(*motion()->units(clip) == before);
    // And redone: the same ids as the first time.
    undo->redo();
    undo->redo();
    undo->redo();
    QCOMPARE(queryUnits(db_, QStringLiteral("greeting"), clip)[0].toObject()["id"].toInteger(), second.id);
    // A accepts the remaining ghosts.
    panel()->selectUnit(second.id);
    timeline()->setFocus();
    QTest::keyClick(timeline(), Qt::Key_A);
    QVERIFY(motion()->units(clip)->units[1].estimated.empty());
    QVERIFY(queryUnits(db_, QStringLiteral("greeting"), clip)[0].toObject()["estimated"].toArray().isEmpty());
    QCOMPARE(undo->count(), 4);
  }

  void aShellsAnnotationAppearsAndNoEditIsLost() {
    const long long clip = captureClip();
    window_->clipsPanel()->chooseClip(clip);
    const auto units = motion()->units(clip)->units;
    QVERIFY(units.size() >= 4);
    const long long shellUnit = units[2].id, editorUnit = units[3].id;
    auto run = test::runAvatara({"db", "annotate", db_, "--unit", QString::number(shellUnit), "--function", "farewell",
                                 "--annotator", "shell"});
    QVERIFY2(run.code == 0, run.err.constData());
    // The editor has not looked yet (no events while the shell ran): an edit now acts on a
    // stale view of the clip, and is refused with the reason shown.
    panel()->selectUnit(editorUnit);
    QVERIFY(!panel()->annotateSelected(QStringLiteral("offer")));
    QVERIFY2(window_->clipsPanel()->message().contains(QStringLiteral("another program")), qPrintable(window_->clipsPanel()->message()));
    // Refreshed, the editor shows the shell's annotation; annotating again now works.
    QTRY_VERIFY_WITH_TIMEOUT(motion()->units(clip)->units[2].annotations.size() == 1, 5000);
    QCOMPARE(motion()->units(clip)->units[2].annotations.front().annotator, std::string("shell"));
    panel()->selectUnit(editorUnit);
    QVERIFY(panel()->annotateSelected(QStringLiteral("offer")));
    // Both are in the file.
    QCOMPARE(queryUnits(db_, QStringLiteral("farewell"), clip).size(), 1);
    QCOMPARE(queryUnits(db_, QStringLiteral("offer"), clip).size(), 1);
    // A shell edit after ours: undoing ours must not take the shell's with it, so it is refused.
    run = test::runAvatara({"db", "annotate", db_, "--unit", QString::number(editorUnit), "--function", "stop"});
    QVERIFY(run.code == 0);
    motion()->undoStack()->undo();
    QCOMPARE(queryUnits(db_, QStringLiteral("stop"), clip).size(), 1);
    QCOMPARE(queryUnits(db_, QStringLiteral("offer"), clip).size(), 1);
    QVERIFY(window_->clipsPanel()->message().contains(QStringLiteral("another program")));
  }

  void aFunctionOutsideTheTaxonomyIsRefused() {
    const long long clip = captureClip();
    window_->clipsPanel()->chooseClip(clip);
    panel()->selectUnit(motion()->units(clip)->units.back().id);
    const std::size_t before = motion()->units(clip)->units.back().annotations.size();
    QVERIFY(!panel()->annotateSelected(QStringLiteral("salute")));
    QVERIFY(window_->clipsPanel()->message().contains(QStringLiteral("'salute'")));
    QCOMPARE(motion()->units(clip)->units.back().annotations.size(), before);
    // In the units table too.
    editor::UnitTableModel* table = window_->clipsPanel()->unitModel();
    const QModelIndex cell = table->index(table->rowCount() - 1, editor::UnitTableModel::Function);
    QVERIFY(!table->setData(cell, QStringLiteral("salute"), Qt::EditRole));
    QVERIFY(table->setData(cell, QStringLiteral("thinking"), Qt::EditRole));
    QCOMPARE(motion()->units(clip)->units.back().annotations.front().function, std::string("thinking"));
  }

  void theClipPlaysOnTheAvatarInStepWithThePlayhead() {
    long long wave = 0;
    for (const auto& c : motion()->clips())
      if (c.name == "wave") wave = c.id;
    window_->clipsPanel()->chooseClip(wave);
    const auto& unit = motion()->units(wave)->units.front();
    const double stroke = unit.phases.at("stroke");
    panel()->seek(0);
    const model::AvatarFrame rest = window_->viewport()->frame();
    panel()->seek(std::round(stroke));
    const model::AvatarFrame raised = window_->viewport()->frame();
    // The waving hand is far from where it started: some of the body moves by a forearm's length.
    float farthest = 0.0f;
    for (std::size_t m = 0; m < rest.meshes.size(); ++m)
      for (std::size_t v = 0; v < rest.meshes[m].positions.size(); ++v)
        farthest = std::max(farthest, glm::length(raised.meshes[m].positions[v] - rest.meshes[m].positions[v]));
    QVERIFY2(farthest > 0.3f, qPrintable(QString::number(farthest)));
    // Zoomed in, a click on the ruler at the stroke shows the same pose.
    timeline()->setView(stroke - 5, stroke + 5);
    panel()->seek(0);
    QTest::mouseClick(timeline(), Qt::LeftButton, {}, at(timeline(), std::round(stroke), AnnotationTimeline::Tier::Ruler));
    QCOMPARE(panel()->playhead(), std::round(stroke));
    QCOMPARE(window_->viewport()->frame().meshes.front().positions, raised.meshes.front().positions);
    // J/K/L shuttle.
    timeline()->setFocus();
    QTest::keyClick(timeline(), Qt::Key_L);
    QVERIFY(panel()->playing());
    QCOMPARE(panel()->speed(), 1.0);
    QTest::keyClick(timeline(), Qt::Key_L);
    QCOMPARE(panel()->speed(), 2.0);
    QTest::keyClick(timeline(), Qt::Key_K);
    QVERIFY(!panel()->playing());
    QTest::keyClick(timeline(), Qt::Key_J);
    QCOMPARE(panel()->speed(), -1.0);
    QTest::keyClick(timeline(), Qt::Key_K);
    // Frame steps.
    panel()->seek(10);
    QTest::keyClick(timeline(), Qt::Key_Right);
    QCOMPARE(panel()->playhead(), 11.0);
    QTest::keyClick(timeline(), Qt::Key_Left);
    QTest::keyClick(timeline(), Qt::Key_Left);
    QCOMPARE(panel()->playhead(), 9.0);
    // Played, the playhead moves on by the clock.
    panel()->seek(0);
    panel()->play();
    QTest::qWait(400);
    panel()->pause();
    QVERIFY2(panel()->playhead() > 4.0, qPrintable(QString::number(panel()->playhead())));
  }

  void aUnitsTransitionsAreListedAndPreviewed() {
    editor::TransitionsPanel* transitions = window_->transitionsPanel();
    QVERIFY(transitions->rebuildGraph());
    const auto report = QJsonDocument::fromJson(test::runAvatara({"db", "check", db_, "--json"}).out).object();
    QVERIFY2(report["transitions"].toInt() > 0, "the graph was not stored");
    // The unit with the most edges, chosen on the timeline.
    long long bestClip = 0, bestUnit = 0;
    std::size_t most = 0;
    for (const auto& c : motion()->clips())
      for (const auto& u : motion()->units(c.id)->units) {
        const std::size_t n = motion()->database().transitionsTouching(c.id, u.first, u.last)->size();
        if (n > most) most = n, bestClip = c.id, bestUnit = u.id;
      }
    QVERIFY(most > 0);
    window_->clipsPanel()->chooseClip(bestClip);
    const auto& units = motion()->units(bestClip)->units;
    const auto unit = std::find_if(units.begin(), units.end(), [&](const auto& u) { return u.id == bestUnit; });
    QTest::mouseClick(timeline(), Qt::LeftButton, {}, at(timeline(), double(unit->first + unit->last) / 2.0, AnnotationTimeline::Tier::Units));
    QCOMPARE(panel()->selectedUnit(), bestUnit);
    QCOMPARE(transitions->transitions().size(), most);
    QCOMPARE(transitions->table()->rowCount(), int(most));
    for (const auto& t : transitions->transitions())
      QVERIFY((t.fromClip == bestClip && t.fromFrame >= unit->first && t.fromFrame <= unit->last) ||
              (t.toClip == bestClip && t.toFrame >= unit->first && t.toFrame <= unit->last));
    // Previewed on the avatar: the body moves while it plays.
    QVERIFY(transitions->preview(0));
    QVERIFY(transitions->previewing());
    const auto first = window_->viewport()->frame().meshes.front().positions;
    QTest::qWait(500);
    QVERIFY(window_->viewport()->frame().meshes.front().positions != first);
    transitions->stop();
    QVERIFY(!transitions->previewing());
  }

  void annotationsGoToElanAndBack() {
    const long long clip = captureClip();
    window_->clipsPanel()->chooseClip(clip);
    const QString eaf = dir_.filePath(QStringLiteral("capture.eaf"));
    QVERIFY(window_->clipsPanel()->exportEaf(eaf));
    const motiondb::ClipUnits ours = *motion()->units(clip);
    // Into a fresh database holding the same capture, as a second annotator's would.
    const QString other = dir_.filePath(QStringLiteral("other.db"));
    QVERIFY(window_->newMotionDatabase(other));
    QVERIFY(window_->clipsPanel()->importFiles({q(test::dataFile("BVH/01_01.bvh"))}));
    QVERIFY(window_->clipsPanel()->importEaf(eaf));
    const motiondb::ClipUnits theirs = *motion()->units(motion()->clips().front().id);
    QCOMPARE(theirs.units.size(), ours.units.size());
    for (std::size_t i = 0; i < ours.units.size(); ++i) {
      QCOMPARE(theirs.units[i].first, ours.units[i].first);
      QCOMPARE(theirs.units[i].last, ours.units[i].last);
      QCOMPARE(theirs.units[i].annotations.size(), ours.units[i].annotations.size());
      for (std::size_t a = 0; a < ours.units[i].annotations.size(); ++a)
        QCOMPARE(theirs.units[i].annotations[a].function, ours.units[i].annotations[a].function);
      QCOMPARE(theirs.units[i].phases.size(), ours.units[i].phases.size());
    }
    // The import is one undo step.
    motion()->undoStack()->undo();
    QVERIFY(motion()->units(motion()->clips().front().id)->units.front().annotations.empty());
    QVERIFY(window_->openMotionDatabase(db_));
  }

  void aDatabaseFailingItsCheckOpensReadOnly() {
    const QString broken = dir_.filePath(QStringLiteral("broken.db"));
    QVERIFY(QFile::copy(db_, broken));
    {
      auto db = motiondb::Database::open(broken.toStdString());
      QVERIFY(db.ok());
      // Two units of a clip made to overlap: check fails, and every row still reads (a row out
      // of range, such as a unit past its clip's end, is refused where it is read).
      QVERIFY(db->connection()
                  .execute("UPDATE units SET last_frame = (SELECT b.first_frame + 1 FROM units b WHERE b.clip_id = units.clip_id AND "
                           "b.first_frame > units.first_frame ORDER BY b.first_frame LIMIT 1) WHERE id = (SELECT a.id FROM units a "
                           "WHERE EXISTS (SELECT 1 FROM units b WHERE b.clip_id = a.clip_id AND b.first_frame > a.first_frame) "
                           "ORDER BY a.id LIMIT 1)")
                  .ok());
    }
    const QByteArray before = [&] {
      QFile f(broken);
      f.open(QIODevice::ReadOnly);
      return f.readAll();
    }();
    QVERIFY(window_->openMotionDatabase(broken));
    QVERIFY(!motion()->readOnlyReason().isEmpty());
    QVERIFY(window_->findChild<QLabel*>(QStringLiteral("clipsFile"))->text().contains(QStringLiteral("read-only")));
    panel()->seek(5);
    QVERIFY(!panel()->splitAtPlayhead());
    QVERIFY(window_->clipsPanel()->message().contains(QStringLiteral("read-only")));
    QVERIFY(window_->openMotionDatabase(db_));
    const auto check = test::runAvatara({"db", "check", broken});
    QCOMPARE(check.code, 1);  // still broken, and no worse
    Q_UNUSED(before);
  }

  void aKilledImportLeavesTheDatabaseWhole() {
    const QString db = dir_.filePath(QStringLiteral("killed.db"));
    QVERIFY(QFile::copy(db_, db));
    const int clipsBefore = QJsonDocument::fromJson(test::runAvatara({"db", "check", db, "--json"}).out).object()["clips"].toInt();
    const fs::path capture = longCapture(dir_.path(), 60);
    QProcess child;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("AVATARA_ANNOTATION_TEST_CHILD"), db + QLatin1Char('|') + q(capture));
    child.setProcessEnvironment(environment);
    child.setProcessChannelMode(QProcess::ForwardedChannels);
    child.start(QCoreApplication::applicationFilePath(), {});
    QVERIFY(child.waitForFinished(180000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);  // killed inside the import's transaction
    const auto check = test::runAvatara({"db", "check", db, "--json"});
    QVERIFY2(check.code == 0, check.out.constData());
    QCOMPARE(QJsonDocument::fromJson(check.out).object()["clips"].toInt(), clipsBefore);
  }

  void cleanupTestCase() {
    clipTester_.reset();
    unitTester_.reset();
    window_.reset();
  }
};

// The killed child: an editor importing a long capture, killed once the import is under way.
static int importThenDie(const QString& job) {
  const QStringList parts = job.split(QLatin1Char('|'));
  MainWindow window;
  window.show();
  if (!window.openFile(q(test::sampleAvatarPath()))) return 3;
  if (!window.openMotionDatabase(parts[0])) return 4;
  // Killed once the import reports progress from inside the database's transaction (the
  // dialog's value moves past the file's first step), however fast the machine imports.
  auto* watch = new QTimer(&window);
  QObject::connect(watch, &QTimer::timeout, [&window] {
    for (auto* dialog : window.findChildren<QProgressDialog*>(QStringLiteral("importProgress")))
      if (dialog->value() >= 1) std::raise(SIGKILL);
  });
  watch->start(1);
  window.clipsPanel()->importFiles({parts[1]});
  return 5;  // the import finished before the kill: the test cannot tell
}

int main(int argc, char** argv) {
  editor::prepareApplication();
  QApplication app(argc, argv);
  const QString child = qEnvironmentVariable("AVATARA_ANNOTATION_TEST_CHILD");
  if (!child.isEmpty()) return importThenDie(child);
  TestEditorAnnotation test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_editor_annotation.moc"
