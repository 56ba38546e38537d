// The editor driven as an animator drives it — QTest mouse and key events on the real widgets,
// the real sample avatar, real OpenGL under Xvfb: a muscle placed by two clicks lands on the
// surface with its mirror across the face; the contraction slider moves the mouth corner as
// the runtime computes; undoing everything saves the original file byte for byte; a painted
// region keeps its weights; a killed editor's changes come back; a malformed layout is an
// issue, not a crash; and the viewport shows the face.
#include <QtTest>

#include <csignal>
#include <fstream>
#include <iterator>

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QInputDialog>
#include <QDoubleSpinBox>
#include <QAction>
#include <QLabel>
#include <QListView>
#include <QListWidget>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QSlider>
#include <QStyleOptionSlider>
#include <QTableWidget>
#include <QUndoStack>
#include <glm/geometric.hpp>

#include "editor/application.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/main_window.h"
#include "package/package.h"
#include "editor/panels/issues_panel.h"
#include "editor/panels/muscle_list_model.h"
#include "editor/panels/muscle_panel.h"
#include "editor/tools/marker_tool.h"
#include "editor/tools/tool.h"
#include "runtime/body/rig.h"
#include "editor/tools/tool_manager.h"
#include "editor/viewport/viewport.h"
#include "runtime/face/face_blend.h"
#include "runtime/face/muscle_layout_writer.h"
#include "runtime/model/avatar_frame.h"
#include "editor/panels/preview_panel.h"
#include "motiondb/clip_import.h"
#include "motiondb/database.h"
#include "runtime/player/performance_player.h"
#include "editor/preview/performance_preview.h"
#include "editor/preview/timeline_view.h"
#include "runtime/player/life.h"
#include "runtime/model/marker_writer.h"
#include "runtime/pipeline/schedule.h"
#include "media_support.h"
#include "test_support.h"

using namespace avatara;
using editor::MainWindow;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The samples folder copied, so that saving writes to a copy and relative paths still hold.
fs::path copySamples(const QTemporaryDir& dir, const std::string& name) {
  const fs::path root = fs::path(dir.path().toStdString()) / name;
  fs::create_directories(root);
  fs::copy(test::sourcePath("samples"), root / "samples", fs::copy_options::recursive);
  return root / "samples/avatars/makehuman/avatar.xml";
}

fs::path layoutOf(const fs::path& avatar) { return avatar.parent_path() / "face/muscles.xml"; }

QPoint toPoint(const QPointF& p) { return p.toPoint(); }

bool waitForFrames(editor::Viewport* viewport, double frames) {
  return QTest::qWaitFor([&] { return viewport->framesDrawn() >= frames; }, 20000);
}

QPoint sliderHandle(QSlider* slider) {
  QStyleOptionSlider option;
  option.initFrom(slider);
  option.orientation = slider->orientation();
  option.minimum = slider->minimum();
  option.maximum = slider->maximum();
  option.sliderPosition = slider->sliderPosition();
  option.sliderValue = slider->value();
  option.subControls = QStyle::SC_All;
  return slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider).center();
}

void clickRow(QListView* list, const QModelIndex& index) {
  list->scrollTo(index);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(index).center());
}

// Clicks a button of the next modal message box, as a user answering it.
void answerNextMessageBox(const QString& buttonText) {
  QTimer::singleShot(0, [buttonText] {
    // Waited for, then looked at: if none came, the test's own check fails on what follows.
    (void)QTest::qWaitFor([] { return qobject_cast<QMessageBox*>(QApplication::activeModalWidget()) != nullptr; }, 20000);
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return;
    for (QAbstractButton* button : box->buttons())
      if (button->text() == buttonText) {
        QTest::mouseClick(button, Qt::LeftButton);
        return;
      }
  });
}

}  // namespace

class TestEditor : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  fs::path avatar_;
  std::string original_;
  std::unique_ptr<MainWindow> window_;

  editor::Viewport* viewport() { return window_->viewport(); }
  editor::AvatarDocument* document() { return window_->document(); }

  glm::vec3 landmark(const std::string& name) {
    const model::Landmark* l = document()->avatar().findLandmark(name);
    if (!l) qFatal("no landmark %s", name.c_str());
    return l->position;
  }

 private slots:
  void initTestCase() {
    avatar_ = copySamples(dir_, "main");
    original_ = readAll(layoutOf(avatar_));
    window_ = std::make_unique<MainWindow>(editor::EditorOptions{60});
    window_->resize(1280, 860);
    window_->show();
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openFile(QString::fromStdString(avatar_.string())));
    QVERIFY(waitForFrames(viewport(), 1));
    QCOMPARE(window_->issuesPanel()->count(), 0);
  }

  void theViewportShowsTheFace() {
    const QImage image = viewport()->grab().toImage();
    QVERIFY(!image.isNull());
    // The nose tip's pixel and its surroundings are the avatar, not the background.
    const auto nose = viewport()->project(landmark("nose_tip"));
    QVERIFY(nose);
    const QColor background(41, 43, 48);
    int face = 0, total = 0;
    const double scale = double(image.width()) / viewport()->width();
    for (int dy = -40; dy <= 40; dy += 8)
      for (int dx = -40; dx <= 40; dx += 8) {
        const QColor c = image.pixelColor(int((nose->x() + dx) * scale), int((nose->y() + dy) * scale));
        ++total;
        if (std::abs(c.red() - background.red()) + std::abs(c.green() - background.green()) + std::abs(c.blue() - background.blue()) > 60)
          ++face;
      }
    QVERIFY2(face > total * 9 / 10, qPrintable(QStringLiteral("%1 of %2 pixels are the face").arg(face).arg(total)));
    // And far off to the side, the background.
    const QColor corner = image.pixelColor(3, 3);
    QVERIFY(std::abs(corner.red() - background.red()) < 12);
  }

  // While the view changes, frames are drawn fast without multisampling; once it is still, the
  // same view is drawn again antialiased: the same picture, with soft edges.
  void theViewportSettlesToAnAntialiasedPicture() {
    QVERIFY(QTest::qWaitFor([&] { return viewport()->settled(); }, 20000));
    editor::OrbitCamera same = viewport()->camera();
    same.orbit(0.0f, 0.0f);  // the same view, drawn again as after any change
    const double before = viewport()->framesDrawn();
    viewport()->setCamera(same);
    QVERIFY(QTest::qWaitFor([&] { return viewport()->framesDrawn() > before; }, 20000));
    QVERIFY(!viewport()->settled());
    const QImage moving = viewport()->grab().toImage();
    QVERIFY(QTest::qWaitFor([&] { return viewport()->settled(); }, 20000));
    QCOMPARE(viewport()->framesDrawn(), before + 2);
    const QImage still = viewport()->grab().toImage();
    QCOMPARE(still.size(), moving.size());
    // Edges gain in-between colours: more distinct colours along the face's silhouette, and
    // everywhere else next to no change.
    long changed = 0, pixels = 0;
    for (int y = 0; y < still.height(); y += 2)
      for (int x = 0; x < still.width(); x += 2, ++pixels) {
        const QRgb a = moving.pixel(x, y), b = still.pixel(x, y);
        changed += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b)) > 24;
      }
    QVERIFY2(changed > 0, "the still picture is not antialiased");
    QVERIFY2(changed < pixels / 20, qPrintable(QStringLiteral("%1 of %2 pixels changed").arg(changed).arg(pixels)));
  }

  // View ▸ Level of Detail draws the avatar as the runtime does far away: the status bar names
  // the level and its triangles, the face still fills the view where it did, and the smile
  // slider still moves it (the full mesh's pose gathered onto the level). Automatic picks the
  // whole mesh for a face close-up and a coarser level for the whole body in a small view.
  void theViewShowsALevelOfDetail() {
    auto* status = window_->findChild<QLabel*>(QStringLiteral("levelOfDetail"));
    QVERIFY(status);
    const auto choose = [&](const char* name) {
      auto* action = window_->findChild<QAction*>(QString::fromLatin1(name));
      QVERIFY(action);
      const double before = viewport()->framesDrawn();
      action->trigger();
      QVERIFY(QTest::qWaitFor([&] { return viewport()->framesDrawn() > before; }, 60000));
    };
    choose("levelOfDetail2");
    QCOMPARE(viewport()->shownLevel(), std::size_t(2));
    QVERIFY2(status->text().startsWith(QStringLiteral("Level of detail 2 (25 %)")), qPrintable(status->text()));
    const QImage image = viewport()->grab().toImage();
    const auto nose = viewport()->project(landmark("nose_tip"));
    QVERIFY(nose);
    const double scale = double(image.width()) / viewport()->width();
    const QColor c = image.pixelColor(int(nose->x() * scale), int(nose->y() * scale));
    QVERIFY2(c.red() > c.blue() + 30, qPrintable(c.name()));  // skin, not the background
    choose("levelOfDetailAuto");
    QCOMPARE(viewport()->shownLevel(), std::size_t(0));  // the face fills the view
    QVERIFY2(status->text().startsWith(QStringLiteral("Whole mesh")), qPrintable(status->text()));
    const double before = viewport()->framesDrawn();
    viewport()->setPreset(editor::ViewPreset::Body);
    QVERIFY(QTest::qWaitFor([&] { return viewport()->framesDrawn() > before; }, 60000));
    QVERIFY2(viewport()->shownLevel() > 0, qPrintable(status->text()));
    choose("levelOfDetail0");
    QCOMPARE(viewport()->shownLevel(), std::size_t(0));
    viewport()->setPreset(editor::ViewPreset::Face);
    QVERIFY(waitForFrames(viewport(), viewport()->framesDrawn() + 1));
  }

  void theMuscleListPassesTheModelTester() {
    QAbstractItemModelTester tester(window_->musclePanel()->model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(window_->musclePanel()->model()->rowCount(), int(document()->boundLinear().size()));
    QVERIFY(window_->musclePanel()->model()->rowCount() >= 26);
  }

  void aMuscleIsPlacedByTwoClicks() {
    QTest::keyClick(window_.get(), Qt::Key_M);
    QCOMPARE(window_->tools()->current()->id(), QStringLiteral("muscle"));
    const glm::vec3 v1Skin = landmark("lower_lid_left"), v2Skin = landmark("mouth_corner_left");
    const auto p1 = viewport()->project(v1Skin), p2 = viewport()->project(v2Skin);
    QVERIFY(p1 && p2);
    const std::size_t before = document()->layout().linear.size();
    const int commands = document()->undoStack()->count();
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, toPoint(*p1));
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, toPoint(*p2));
    QCOMPARE(document()->layout().linear.size(), before + 1);
    QCOMPARE(document()->undoStack()->count(), commands + 1);
    const face::LinearMuscleSpec placed = document()->layout().linear.back();
    QCOMPARE(window_->state()->selectedMuscle(), placed.muscle.name);

    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    QVERIFY(!document()->isModified());
    auto saved = face::loadMuscleLayout(layoutOf(avatar_));
    QVERIFY2(saved.ok(), saved.ok() ? "" : saved.error().message.c_str());
    const face::LinearMuscleSpec* found = nullptr;
    for (const auto& spec : saved->linear)
      if (spec.muscle.name == placed.muscle.name) found = &spec;
    QVERIFY(found);
    // V2 on the skin where clicked (a pixel is a fraction of a millimetre here); V1 under the
    // skin by the attachment depth.
    QVERIFY2(glm::distance(found->muscle.insertion, v2Skin) < 1e-3f,
             qPrintable(QStringLiteral("V2 is %1 mm from the mouth corner").arg(1000.0 * glm::distance(found->muscle.insertion, v2Skin))));
    const float depth = glm::distance(found->muscle.attachment, v1Skin);
    QVERIFY2(std::abs(depth - window_->state()->attachmentDepth()) < 1.5e-3f, qPrintable(QString::number(depth)));
    QVERIFY(found->muscle.attachment.z < v1Skin.z);  // inside the head, not in front of it
    // Its mirror, across the face.
    QCOMPARE(found->side, face::Side::Left);
    face::MuscleLayout mirrored = *saved;
    face::mirrorPartners(mirrored);
    const face::LinearMuscleSpec* partner = nullptr;
    for (const auto& spec : mirrored.linear)
      if (spec.muscle.name == found->mirror) partner = &spec;
    QVERIFY(partner);
    QVERIFY(std::abs(partner->muscle.insertion.x + found->muscle.insertion.x - 2.0f * saved->symmetryX) < 1e-6f);
    QVERIFY(glm::distance(partner->muscle.insertion, landmark("mouth_corner_right")) < 2e-3f);
    // The mirror is drawn and bound too.
    QVERIFY(document()->face().rig.channel(found->mirror).has_value());
  }

  void aHandleDragIsOneStepOfTheHistory() {
    const std::string muscle = window_->state()->selectedMuscle();
    const face::LinearMuscleSpec before = *document()->findLinear(muscle);
    const auto v2 = viewport()->project(before.muscle.insertion);
    QVERIFY(v2);
    const int commands = document()->undoStack()->count();
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*v2));
    for (int i = 1; i <= 5; ++i) QTest::mouseMove(viewport(), toPoint(*v2 + QPointF(0, -3.0 * i)));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*v2 + QPointF(0, -15)));
    QCOMPARE(document()->undoStack()->count(), commands + 1);
    const face::LinearMuscleSpec after = *document()->findLinear(muscle);
    QVERIFY(after.muscle.insertion.y > before.muscle.insertion.y + 1e-3f);  // dragged up the face
    // Still on the skin: the drag snaps to the surface.
    const auto hit = viewport()->pick(*viewport()->project(after.muscle.insertion));
    QVERIFY(hit && glm::distance(hit->point, after.muscle.insertion) < 1e-3f);
    // A second drag is a second step, even of the same end.
    const QPoint end = toPoint(*v2 + QPointF(0, -15));
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*viewport()->project(after.muscle.insertion)));
    QTest::mouseMove(viewport(), end + QPoint(6, 0));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, end + QPoint(6, 0));
    QCOMPARE(document()->undoStack()->count(), commands + 2);
    // A drag that ends where it began leaves no step.
    const glm::vec3 there = document()->findLinear(muscle)->muscle.insertion;
    const QPoint from = end + QPoint(6, 0);
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*viewport()->project(there)));
    QTest::mouseMove(viewport(), from + QPoint(0, 12));
    QTest::mouseMove(viewport(), from);
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, from);
    QCOMPARE(document()->findLinear(muscle)->muscle.insertion, there);
    QCOMPARE(document()->undoStack()->count(), commands + 2);
  }

  // K's handle sits on the line, K from V2 toward V1: dragged toward V1 it stretches the pull.
  void theElasticityHandleStretchesThePull() {
    const std::string muscle = window_->state()->selectedMuscle();
    const face::LinearMuscleSpec* bound = nullptr;
    for (const auto& spec : document()->boundLinear())
      if (spec.muscle.name == muscle) bound = &spec;
    QVERIFY(bound);
    const face::LinearMuscle before = bound->muscle;
    const glm::vec3 axis = glm::normalize(before.insertion - before.attachment);
    const auto k = viewport()->project(before.insertion - axis * before.elasticity);
    const auto v1 = viewport()->project(before.attachment), v2 = viewport()->project(before.insertion);
    QVERIFY(k && v1 && v2);
    QVERIFY2(std::hypot(k->x() - v2->x(), k->y() - v2->y()) > 10.0, "the K handle is under V2 at this zoom");
    const QPointF toward = (*v1 - *v2) / std::hypot(v1->x() - v2->x(), v1->y() - v2->y());
    const int commands = document()->undoStack()->count();
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*k));
    for (int i = 1; i <= 4; ++i) QTest::mouseMove(viewport(), toPoint(*k + toward * (3.0 * i)));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*k + toward * 12.0));
    QCOMPARE(document()->undoStack()->count(), commands + 1);
    const float after = document()->findLinear(document()->ownerOf(muscle)->name)->muscle.elasticity;
    const float expected = before.elasticity + 12.0f / viewport()->pixelsPerUnit(before.insertion);
    QVERIFY2(std::abs(after - expected) < 0.25f * (expected - before.elasticity),
             qPrintable(QStringLiteral("K %1 → %2, expected about %3").arg(before.elasticity).arg(after).arg(expected)));
  }

  void theContractionSliderMovesTheMouthCornerAsTheRuntimeDoes() {
    auto* list = window_->findChild<QListView*>(QStringLiteral("muscleList"));
    QVERIFY(list);
    const QModelIndex row = window_->musclePanel()->model()->indexOf(QStringLiteral("zygomatic_major_left"));
    QVERIFY(row.isValid());
    clickRow(list, row);
    QCOMPARE(window_->state()->selectedMuscle(), std::string("zygomatic_major_left"));
    const bool modified = document()->isModified();
    const int commands = document()->undoStack()->count();
    QSlider* slider = window_->musclePanel()->contractionSlider();
    const QPoint handle = sliderHandle(slider);
    QTest::mousePress(slider, Qt::LeftButton, {}, handle);
    for (int i = 1; i <= 10; ++i) QTest::mouseMove(slider, handle + QPoint(i * slider->width() / 14, 0));
    QTest::mouseRelease(slider, Qt::LeftButton, {}, handle + QPoint(10 * slider->width() / 14, 0));
    const int value = slider->value();
    QVERIFY2(value > 40, qPrintable(QString::number(value)));
    QCOMPARE(window_->state()->contraction("zygomatic_major_left"), float(value) / 100.0f);

    // The runtime's own answer for that contraction, with its mirrored partner.
    const face::FaceModel& face = document()->face();
    face::FaceBlend blend(face.rig, face.bound);
    blend.addChannel(*face.rig.channel("zygomatic_major_left"), float(value) / 100.0f);
    blend.addChannel(*face.rig.channel("zygomatic_major_right"), float(value) / 100.0f);
    model::AvatarFrame expected = model::restFrame(document()->avatar());
    face::evaluate(document()->avatar(), face.rig, blend.pose(), expected);
    const model::Landmark* corner = document()->avatar().findLandmark("mouth_corner_left");
    QVERIFY(corner && corner->vertex);
    const std::size_t skin = document()->faceMesh();
    const glm::vec3 shown = viewport()->frame().meshes[skin].positions[*corner->vertex];
    const glm::vec3 computed = expected.meshes[skin].positions[*corner->vertex];
    QVERIFY(glm::distance(shown, computed) < 1e-6f);
    QVERIFY2(shown.y - corner->position.y > 2e-3f, qPrintable(QString::number(shown.y - corner->position.y)));  // it rose
    QVERIFY(shown.x - corner->position.x > 1e-3f);  // and widened
    QCOMPARE(document()->isModified(), modified);  // a preview is not an edit
    QCOMPARE(document()->undoStack()->count(), commands);
  }

  void valuesTheRuntimeRefusesAreShownAndNotApplied() {
    auto* omega = window_->findChild<QDoubleSpinBox*>(QStringLiteral("zoneAngle"));
    QVERIFY(omega);
    const face::LinearMuscleSpec before = *document()->findLinear("zygomatic_major_left");
    omega->setFocus();
    omega->selectAll();
    QTest::keyClicks(omega, QStringLiteral("200"));
    QTest::keyClick(omega, Qt::Key_Return);
    QCOMPARE(*document()->findLinear("zygomatic_major_left"), before);
    auto* problem = window_->findChild<QLabel*>(QStringLiteral("muscleProblem"));
    QVERIFY(problem && problem->text().contains(QStringLiteral("180")));
    QVERIFY(omega->styleSheet().contains(QStringLiteral("background")));
    // A value it accepts is applied, as one step however many keys it took.
    const int commands = document()->undoStack()->count();
    omega->selectAll();
    QTest::keyClicks(omega, QStringLiteral("31"));
    QVERIFY2(problem->text().isEmpty(), qPrintable(problem->text() + " / " + omega->text()));  // right as soon as it is typed
    QTest::keyClick(omega, Qt::Key_Return);
    QVERIFY(std::abs(document()->findLinear("zygomatic_major_left")->muscle.zoneAngle - 31.0f * 3.14159265f / 180.0f) < 1e-4f);
    QCOMPARE(document()->undoStack()->count(), commands + 1);
    QVERIFY(problem->text().isEmpty());
  }

  void aPaintedRegionKeepsItsWeights() {
    QTest::keyClick(window_.get(), Qt::Key_B);
    QCOMPARE(window_->tools()->current()->id(), QStringLiteral("brush"));
    auto* create = window_->findChild<QPushButton*>(QStringLiteral("newRegion"));
    QVERIFY(create);
    QTest::mouseClick(create, Qt::LeftButton);
    const std::string region = window_->state()->selectedRegion();
    QVERIFY(!region.empty());
    const glm::vec3 cheek = 0.5f * (landmark("lower_lid_left") + landmark("mouth_corner_left"));
    const auto at = viewport()->pick(*viewport()->project(cheek));
    QVERIFY(at);
    const auto p = viewport()->project(at->point);
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*p));
    QTest::mouseMove(viewport(), toPoint(*p + QPointF(4, 0)));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*p + QPointF(4, 0)));
    const face::NamedRegion* painted = document()->layout().findRegion(region);
    QVERIFY(painted && painted->definition.painted());
    const model::RegionShape& shape = *painted->definition.painted();
    auto weightAt = [&](std::uint32_t v) {
      for (std::size_t i = 0; i < shape.vertices.size(); ++i)
        if (shape.vertices[i] == v) return shape.weights[i];
      return 0.0f;
    };
    QVERIFY(weightAt(at->vertex) > 0.4f);
    // X-mirror painted the other cheek too.
    const geometry::Mesh& mesh = document()->avatar().meshAt(document()->faceMesh())->mesh;
    const glm::vec3 mirrored = face::mirrorPoint(mesh.positions[at->vertex], document()->layout().symmetryX);
    std::uint32_t other = 0;
    for (std::uint32_t v = 1; v < mesh.positions.size(); ++v)
      if (glm::distance(mesh.positions[v], mirrored) < glm::distance(mesh.positions[other], mirrored)) other = v;
    QVERIFY(weightAt(other) > 0.4f);
    // Far away, nothing.
    QCOMPARE(weightAt(*document()->avatar().findLandmark("chin")->vertex), 0.0f);
    // Saved and read back, with the mesh's signature.
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    auto saved = face::loadMuscleLayout(layoutOf(avatar_));
    QVERIFY(saved.ok());
    QVERIFY(saved->findRegion(region) && *saved->findRegion(region) == *painted);
    QCOMPARE(shape.signature, geometry::meshSignature(mesh));
    QTest::keyClick(window_.get(), Qt::Key_S);  // back to the select tool
  }

  void thePivotToolMovesTheJawAndThePreviewOpensIt() {
    QTest::keyClick(window_.get(), Qt::Key_P);
    QCOMPARE(window_->tools()->current()->id(), QStringLiteral("pivot"));
    const face::RotatorSpec* jaw = document()->findRotator("jaw");
    QVERIFY(jaw);
    const glm::vec3 before = jaw->rotator.pivot;
    const auto p = viewport()->project(before);
    QVERIFY(p);
    const int commands = document()->undoStack()->count();
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*p));
    QTest::mouseMove(viewport(), toPoint(*p + QPointF(0, 4)));
    QTest::mouseMove(viewport(), toPoint(*p + QPointF(0, 8)));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*p + QPointF(0, 8)));
    QCOMPARE(window_->state()->selectedRotator(), std::string("jaw"));
    QCOMPARE(document()->undoStack()->count(), commands + 1);
    QVERIFY(document()->findRotator("jaw")->rotator.pivot.y < before.y - 1e-4f);  // dragged down
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(document()->findRotator("jaw")->rotator.pivot, before);

    // The rotators panel's preview turns the jaw: the lower lip drops, the upper stays.
    auto* preview = window_->findChild<QSlider*>(QStringLiteral("rotatorPreview"));
    QVERIFY(preview && preview->isEnabled());
    const QPoint handle = sliderHandle(preview);
    QTest::mousePress(preview, Qt::LeftButton, {}, handle);
    QTest::mouseMove(preview, handle + QPoint(preview->width() / 2, 0));
    QTest::mouseRelease(preview, Qt::LeftButton, {}, handle + QPoint(preview->width() / 2, 0));
    QVERIFY(preview->value() > 30);
    const std::size_t skin = document()->faceMesh();
    const model::Landmark* lower = document()->avatar().findLandmark("lower_lip_center");
    const model::Landmark* upper = document()->avatar().findLandmark("upper_lip_center");
    const auto& shown = viewport()->frame().meshes[skin].positions;
    const float lowerDrop = lower->position.y - shown[*lower->vertex].y, upperDrop = upper->position.y - shown[*upper->vertex].y;
    QVERIFY2(lowerDrop > 3e-3f, qPrintable(QString::number(lowerDrop)));
    QVERIFY2(std::abs(upperDrop) < lowerDrop / 3.0f, qPrintable(QString::number(upperDrop)));
    window_->state()->clearPreview();
    QTest::keyClick(window_.get(), Qt::Key_S);
  }

  void markersMoveAndTheBipedIsRefittedToThem() {
    QTest::keyClick(window_.get(), Qt::Key_K);
    QCOMPARE(window_->tools()->current()->id(), QStringLiteral("marker"));
    QTest::keyClick(window_.get(), Qt::Key_3);  // the body view
    const glm::vec3 before = document()->markers().at("wrist_left");
    const auto p = viewport()->project(before);
    QVERIFY(p);
    const int commands = document()->undoStack()->index();
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*p));
    QTest::mouseMove(viewport(), toPoint(*p + QPointF(0, -3)));
    QTest::mouseMove(viewport(), toPoint(*p + QPointF(0, -6)));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*p + QPointF(0, -6)));
    QCOMPARE(document()->undoStack()->index(), commands + 1);
    const glm::vec3 moved = document()->markers().at("wrist_left");
    QVERIFY(moved.y > before.y + 0.005f);
    QVERIFY(document()->rigIsStale());
    // Refit: the wrist joint follows its marker, and the weights are recomputed.
    auto wrist = [&] {
      const body::Rig& rig = *document()->rig();
      return editor::jointPositions(rig)[*rig.skeleton.find("hand_left")];  // placed at the wrist marker
    };
    const float gapBefore = glm::distance(wrist(), moved);
    QTest::keyClick(window_.get(), Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(!document()->rigIsStale());
    QVERIFY2(glm::distance(wrist(), moved) < gapBefore * 0.5f, qPrintable(QString::number(glm::distance(wrist(), moved))));
    // Clicking a joint selects it (its weights are the overlay).
    const auto elbow = viewport()->project(editor::jointPositions(*document()->rig())[*document()->rig()->skeleton.find("forearm_left")]);
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, toPoint(*elbow));
    QCOMPARE(window_->state()->selectedJoint(), std::string("forearm_left"));
    // Saved into the description's <skeleton>.
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    const std::string text = readAll(avatar_);
    char line[96];
    std::snprintf(line, sizeof line, "name=\"wrist_left\" position=\"%.4f %.4f %.4f\"", double(moved.x), double(moved.y), double(moved.z));
    QVERIFY2(text.find(line) != std::string::npos, line);
    QTest::keyClick(window_.get(), Qt::Key_1);
    QTest::keyClick(window_.get(), Qt::Key_S);
  }

  void aLandmarkSlidesAlongTheSkinAndIsSaved() {
    QTest::keyClick(window_.get(), Qt::Key_L);
    QCOMPARE(window_->tools()->current()->id(), QStringLiteral("landmark"));
    const model::Landmark before = *document()->findLandmark("nose_tip");
    const auto p = viewport()->project(before.position);
    QVERIFY(p);
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*p));
    QTest::mouseMove(viewport(), toPoint(*p + QPointF(0, 5)));
    QTest::mouseMove(viewport(), toPoint(*p + QPointF(0, 10)));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*p + QPointF(0, 10)));
    const model::Landmark after = *document()->findLandmark("nose_tip");
    QVERIFY(after.position.y < before.position.y - 1e-3f);  // down the nose
    QVERIFY(after.vertex && *after.vertex != *before.vertex);
    QCOMPARE(after.position, document()->avatar().meshAt(document()->faceMesh())->mesh.positions[*after.vertex]);  // on the skin
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    // The description loads with the landmark where it was put.
    auto reloaded = test::loadAvatarFile(avatar_.string());
    QVERIFY2(reloaded.ok(), reloaded.ok() ? "" : reloaded.error().message.c_str());
    QCOMPARE(reloaded->findLandmark("nose_tip")->vertex, after.vertex);
    QTest::keyClick(window_.get(), Qt::Key_S);
  }

  void theSymmetryReportShowsASymmetricSample() {
    QTest::keyClick(window_.get(), Qt::Key_R, Qt::ControlModifier);
    QDialog* dialog = nullptr;
    QVERIFY(QTest::qWaitFor([&] { return (dialog = window_->findChild<QDialog*>(QStringLiteral("symmetryReport"))) != nullptr; }));
    auto* table = dialog->findChild<QTableWidget*>();
    QVERIFY(table);
    // The placed muscle is mirrored and every sample muscle follows its left side.
    QCOMPARE(table->rowCount(), 0);
    dialog->close();
  }

  void anExpressionIsChangedAndANewOneMadeFromTheSliders() {
    auto* shown = window_->findChild<QComboBox*>(QStringLiteral("shownExpression"));
    QVERIFY(shown);
    shown->setCurrentIndex(shown->findData(QStringLiteral("expression:joy")));
    QCOMPARE(window_->state()->expression(), std::string("joy"));
    auto* au12 = window_->findChild<QSlider*>(QStringLiteral("au12"));
    QVERIFY(au12);
    QCOMPARE(au12->value(), 100);  // joy's own lip-corner puller
    const face::Expression joyBefore = *document()->findExpression("joy");
    const float mildBefore = document()->findExpression("joy_mild")->actionUnits.at(12);
    const int commands = document()->undoStack()->index();  // the pivot drag undone above is dropped by the next push
    const QPoint handle = sliderHandle(au12);
    QTest::mousePress(au12, Qt::LeftButton, {}, handle);
    for (int i = 1; i <= 4; ++i) QTest::mouseMove(au12, handle - QPoint(i * au12->width() / 10, 0));
    QTest::mouseRelease(au12, Qt::LeftButton, {}, handle - QPoint(4 * au12->width() / 10, 0));
    QVERIFY(au12->value() < 90);
    QCOMPARE(document()->undoStack()->index(), commands + 1);  // one drag, one step
    const float joy12 = document()->findExpression("joy")->actionUnits.at(12);
    QVERIFY2(joy12 < 0.8f && joy12 > 0.3f, qPrintable(QString::number(joy12)));
    // What is based on joy follows it.
    QVERIFY(std::abs(document()->findExpression("joy_mild")->actionUnits.at(12) - joy12 * 0.4f) < 1e-6f);
    QVERIFY(document()->findExpression("joy_mild")->actionUnits.at(12) < mildBefore);

    // A new expression from the sliders, named in the dialog.
    QTimer::singleShot(0, [] {
      (void)QTest::qWaitFor([] { return qobject_cast<QInputDialog*>(QApplication::activeModalWidget()) != nullptr; }, 20000);
      if (auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget())) {
        dialog->setTextValue(QStringLiteral("wry_smile"));
        dialog->accept();
      }
    });
    QTest::mouseClick(window_->findChild<QPushButton*>(QStringLiteral("newExpression")), Qt::LeftButton);
    const face::Expression* wry = document()->findExpression("wry_smile");
    QVERIFY(wry);
    QCOMPARE(wry->actionUnits.at(12), joy12);
    QCOMPARE(window_->state()->expression(), std::string("wry_smile"));
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    const fs::path folder = avatar_.parent_path() / "face";
    auto saved = face::loadFaceKnowledge(folder / "action_units.xml", folder / "expressions.xml", folder / "visemes.xml");
    QVERIFY2(saved.ok(), saved.ok() ? "" : saved.error().message.c_str());
    QVERIFY(saved->findExpression("wry_smile") && saved->findExpression("wry_smile")->actionUnits == wry->actionUnits);
    QCOMPARE(saved->findExpression("joy")->actionUnits.at(12), joy12);
    QVERIFY(!(saved->findExpression("joy")->actionUnits == joyBefore.actionUnits));
    shown->setCurrentIndex(0);
  }

  // Viseme 9 ("a") shown: its lips-part slider (AU 25) closes the mouth when dragged down, its jaw
  // channel opens it when raised, and both are saved into visemes.xml, nothing else changed.
  void aVisemeIsEditedFromItsSlidersAndSaved() {
    auto* shown = window_->findChild<QComboBox*>(QStringLiteral("shownExpression"));
    shown->setCurrentIndex(shown->findData(QStringLiteral("viseme:9")));
    auto* au25 = window_->findChild<QSlider*>(QStringLiteral("au25"));
    auto* jaw = window_->findChild<QSlider*>(QStringLiteral("channel_jaw"));
    QVERIFY(au25 && jaw);
    QCOMPARE(au25->value(), 100);
    QVERIFY(au25->isEnabled());
    const face::Viseme before = *document()->findViseme(9);
    const std::vector<face::Viseme> allBefore = document()->face().knowledge.visemes;
    const std::size_t face = document()->faceMesh();
    auto opening = [&] {
      const auto& positions = viewport()->frame().meshes[face].positions;
      return glm::distance(positions[*document()->avatar().findLandmark("upper_lip_center")->vertex],
                           positions[*document()->avatar().findLandmark("lower_lip_center")->vertex]);
    };
    const float wide = opening();
    const int commands = document()->undoStack()->index();
    const QPoint handle = sliderHandle(au25);
    QTest::mousePress(au25, Qt::LeftButton, {}, handle);
    for (int i = 1; i <= 4; ++i) QTest::mouseMove(au25, handle - QPoint(i * au25->width() / 10, 0));
    QTest::mouseRelease(au25, Qt::LeftButton, {}, handle - QPoint(4 * au25->width() / 10, 0));
    QCOMPARE(document()->undoStack()->index(), commands + 1);  // one drag, one step
    const float drop = document()->findViseme(9)->actionUnits.at(25);
    QVERIFY2(drop < 0.8f && drop > 0.3f, qPrintable(QString::number(drop)));
    const float narrower = opening();
    QVERIFY2(narrower < wide - 0.001f, qPrintable(QStringLiteral("%1 → %2 m").arg(wide).arg(narrower)));

    jaw->setFocus();
    QTest::keyClick(jaw, Qt::Key_PageUp);  // a tenth of the jaw's range more
    const face::Viseme* after = document()->findViseme(9);
    const auto channel = std::find_if(after->channels.begin(), after->channels.end(),
                                      [](const face::ChannelValue& c) { return c.channel == "jaw"; });
    QVERIFY(channel != after->channels.end());
    QVERIFY2(channel->value > 1.0f && channel->value < 5.0f, qPrintable(QString::number(channel->value)));  // degrees
    QVERIFY(opening() > narrower);

    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    const fs::path folder = avatar_.parent_path() / "face";
    auto saved = face::loadFaceKnowledge(folder / "action_units.xml", folder / "expressions.xml", folder / "visemes.xml");
    QVERIFY2(saved.ok(), saved.ok() ? "" : saved.error().message.c_str());
    QVERIFY(saved->findViseme(9)->sameAs(*after));
    QVERIFY(!saved->findViseme(9)->sameAs(before));
    for (const face::Viseme& v : allBefore)
      if (v.id != 9) QVERIFY2(saved->findViseme(v.id)->sameAs(v), v.name.c_str());
    shown->setCurrentIndex(0);
  }

  void aMuscleDraggedOutOfItsRegionIsAWarning() {
    QTest::keyClick(window_.get(), Qt::Key_S);
    auto* list = window_->findChild<QListView*>(QStringLiteral("muscleList"));
    clickRow(list, window_->musclePanel()->model()->indexOf(QStringLiteral("frontalis_inner_left")));
    const face::LinearMuscleSpec spec = *document()->findLinear("frontalis_inner_left");
    QCOMPARE(spec.region, std::string("brow_left"));
    const auto v2 = viewport()->project(spec.muscle.insertion);
    const auto target = viewport()->project(landmark("nose_tip"));
    QVERIFY(v2 && target);
    QCOMPARE(window_->issuesPanel()->count(), 0);
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*v2));
    QTest::mouseMove(viewport(), toPoint((*v2 + *target) / 2));
    QTest::mouseMove(viewport(), toPoint(*target));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*target));
    QVERIFY(window_->issuesPanel()->count() >= 1);
    const QString warning = window_->issuesPanel()->list()->item(0)->text();
    QVERIFY2(warning.contains(QStringLiteral("frontalis_inner_left")) && warning.contains(QStringLiteral("brow_left")), qPrintable(warning));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(window_->issuesPanel()->count(), 0);
  }

  void aRegionShapeIsDraggedByItsHandle() {
    QTest::keyClick(window_.get(), Qt::Key_G);
    QCOMPARE(window_->tools()->current()->id(), QStringLiteral("shape"));
    auto* regions = window_->findChild<QListWidget*>(QStringLiteral("regionList"));
    const auto found = regions->findItems(QStringLiteral("lips"), Qt::MatchExactly);
    QVERIFY(!found.isEmpty());
    QTest::mouseClick(regions->viewport(), Qt::LeftButton, {}, regions->visualItemRect(found.front()).center());
    QCOMPARE(window_->state()->selectedRegion(), std::string("lips"));
    const face::NamedRegion before = *document()->layout().findRegion("lips");
    const model::RegionShape& ellipsoid = before.definition.include[0].shapes[0];
    QCOMPARE(ellipsoid.kind, model::RegionShape::Kind::Ellipsoid);
    // The x radius handle, dragged outward: a wider region, as one step.
    const auto handle = viewport()->project(ellipsoid.a + glm::vec3(ellipsoid.b.x, 0, 0));
    QVERIFY(handle);
    const int steps = document()->undoStack()->index();
    const std::size_t selectedBefore = document()->face().rig.boundVertexCount();
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*handle));
    QTest::mouseMove(viewport(), toPoint(*handle + QPointF(8, 0)));
    QTest::mouseMove(viewport(), toPoint(*handle + QPointF(16, 0)));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*handle + QPointF(16, 0)));
    QCOMPARE(document()->undoStack()->index(), steps + 1);
    const model::RegionShape& wider = document()->layout().findRegion("lips")->definition.include[0].shapes[0];
    QVERIFY2(wider.b.x > ellipsoid.b.x + 2e-3f, qPrintable(QString::number(wider.b.x - ellipsoid.b.x)));
    QCOMPARE(wider.b.y, ellipsoid.b.y);  // only that radius
    QVERIFY(document()->face().rig.boundVertexCount() >= selectedBefore);  // the lips' muscles reach as far or further

    // A facing shape has an arrow at its group's centre; the handle on the cone's rim, dragged
    // away from the arrow, accepts normals further from its direction (a smaller min-cosine).
    QTest::mouseClick(regions->viewport(), Qt::LeftButton, {},
                      regions->visualItemRect(regions->findItems(QStringLiteral("upper_face"), Qt::MatchExactly).front()).center());
    const model::RegionGroup group = document()->layout().findRegion("upper_face")->definition.include[1];
    QCOMPARE(group.shapes[1].kind, model::RegionShape::Kind::Facing);
    const glm::vec3 centre = 0.5f * (group.shapes[0].a + group.shapes[0].b);
    const glm::vec3 d = glm::normalize(group.shapes[1].b);  // (0, -1, 0): the rim handle lies off it, toward +x or +z
    const float angle = std::acos(group.shapes[1].radius);
    const glm::vec3 side = glm::normalize(glm::cross(glm::cross(d, glm::vec3(1, 0, 0)), d));
    const auto rim = viewport()->project(centre + 0.03f * (std::cos(angle) * d + std::sin(angle) * side));
    const auto tip = viewport()->project(centre + 0.03f * d);
    QVERIFY(rim && tip);
    const QPointF away = (*rim - *tip) / std::hypot(rim->x() - tip->x(), rim->y() - tip->y());
    const int facingSteps = document()->undoStack()->index();
    QTest::mousePress(viewport(), Qt::LeftButton, {}, toPoint(*rim));
    QTest::mouseMove(viewport(), toPoint(*rim + away * 10.0));
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, toPoint(*rim + away * 20.0));
    QCOMPARE(document()->undoStack()->index(), facingSteps + 1);
    const float cosine = document()->layout().findRegion("upper_face")->definition.include[1].shapes[1].radius;
    QVERIFY2(cosine < group.shapes[1].radius - 0.02f, qPrintable(QStringLiteral("%1 → %2").arg(group.shapes[1].radius).arg(cosine)));
    QTest::keyClick(window_.get(), Qt::Key_S);
  }

  void undoingEverythingSavesTheOriginalBytes() {
    QUndoStack* undo = document()->undoStack();
    QVERIFY(undo->count() >= 4);
    while (undo->canUndo()) QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), 0);
    QVERIFY(document()->isModified());  // the last save had the muscle and the region
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    QVERIFY(!document()->isModified());
    QVERIFY(readAll(layoutOf(avatar_)) == original_);
    QVERIFY(readAll(avatar_.parent_path() / "face/expressions.xml") ==
            readAll(test::sourcePath("samples/avatars/makehuman/face/expressions.xml")));
    QVERIFY(readAll(avatar_.parent_path() / "face/visemes.xml") ==
            readAll(test::sourcePath("samples/avatars/makehuman/face/visemes.xml")));
    QVERIFY(readAll(avatar_) == readAll(test::sampleAvatarPath()));
  }

  void theShortcutsDialogListsEveryShortcut() {
    QTest::keyClick(window_.get(), Qt::Key_Slash, Qt::ControlModifier);
    QDialog* dialog = nullptr;
    QVERIFY(QTest::qWaitFor([&] { return (dialog = window_->findChild<QDialog*>(QStringLiteral("shortcuts"))) != nullptr; }));
    auto* table = dialog->findChild<QTableWidget*>();
    QVERIFY(table);
    QStringList keys;
    for (int r = 0; r < table->rowCount(); ++r) keys << table->item(r, 1)->text();
    QVERIFY(keys.size() >= 15);
    for (const char* key : {"Ctrl+Z", "Ctrl+S", "M", "B", "W", "F"}) QVERIFY2(keys.contains(QString::fromLatin1(key)), key);
    dialog->close();
  }

  void aMalformedLayoutIsAnIssueNotACrash() {
    const fs::path avatar = copySamples(dir_, "broken");
    std::string text = readAll(layoutOf(avatar));
    const std::size_t at = text.find("outer-radius=\"0.082\"");
    QVERIFY(at != std::string::npos);
    text.replace(at, std::strlen("outer-radius=\"0.082\""), "outer-radius=\"0.010\"");
    const int line = int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n')) + 1;
    std::ofstream(layoutOf(avatar), std::ios::binary) << text;

    QVERIFY(!window_->openFile(QString::fromStdString(avatar.string())));
    QVERIFY(window_->document() == nullptr);
    QCOMPARE(window_->issuesPanel()->count(), 1);
    const QString message = window_->issuesPanel()->list()->item(0)->text();
    // The element's start line or the attribute's: the reader names the element.
    QVERIFY2(message.contains(QStringLiteral("muscles.xml:")) && message.contains(QStringLiteral("Rf > Rs")), qPrintable(message));
    const auto place = editor::sourcePlaceOf(message.toStdString());
    QVERIFY(place && std::abs(place->line - line) <= 2);
    // Activating it shows the file at that line.
    QListWidget* issues = window_->issuesPanel()->list();
    issues->setCurrentRow(0);
    emit issues->itemActivated(issues->item(0));
    auto* source = window_->findChild<QPlainTextEdit*>(QStringLiteral("source"));
    QVERIFY(source);
    QCOMPARE(source->textCursor().blockNumber() + 1, place->line);
    source->window()->close();
    // The editor still works: the good copy opens again.
    QVERIFY(window_->openFile(QString::fromStdString(avatar_.string())));
  }

  void aKilledEditorsChangesAreRecovered() {
    const fs::path avatar = copySamples(dir_, "killed");
    QProcess child;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("AVATARA_EDITOR_TEST_CHILD"), QString::fromStdString(avatar.string()));
    child.setProcessEnvironment(environment);
    child.setProcessChannelMode(QProcess::ForwardedChannels);
    child.start(QCoreApplication::applicationFilePath(), {});
    QVERIFY(child.waitForFinished(120000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);  // SIGKILL, with changes unsaved
    const fs::path recovery = layoutOf(avatar).string() + ".recovery";
    QVERIFY(fs::exists(recovery));
    QCOMPARE(readAll(layoutOf(avatar)), original_);  // the original is never written over
    QCOMPARE(readAll(avatar), readAll(test::sampleAvatarPath()));
    const glm::vec3 wristBefore = model::readSkeletonMarkers(avatar).at("wrist_left");

    answerNextMessageBox(QStringLiteral("Recover"));
    QVERIFY(window_->openFile(QString::fromStdString(avatar.string())));
    QVERIFY(document()->isModified());
    const face::LinearMuscleSpec* muscle = document()->findLinear("zygomatic_major_left");
    QVERIFY(muscle);
    QVERIFY2(std::abs(muscle->muscle.elasticity - 0.0042f) < 1e-6f, qPrintable(QString::number(muscle->muscle.elasticity)));
    QVERIFY2(document()->markers().at("wrist_left").y > wristBefore.y + 0.002f, "the dragged marker was not recovered");
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    QVERIFY(!fs::exists(recovery));  // saved: nothing left to recover
    QVERIFY(!fs::exists(avatar.string() + ".recovery"));
    QVERIFY(model::readSkeletonMarkers(avatar).at("wrist_left").y > wristBefore.y + 0.002f);
    auto saved = face::loadMuscleLayout(layoutOf(avatar));
    QVERIFY(saved.ok());
    for (const auto& spec : saved->linear)
      if (spec.muscle.name == "zygomatic_major_left") QVERIFY(std::abs(spec.muscle.elasticity - 0.0042f) < 1e-6f);
  }

  // A sentence typed in the preview dock is performed: its words and visemes on the timeline,
  // the lips closed where the timeline's playhead is on the m of "form", open on a vowel.
  void aTypedSentenceIsPerformedWithItsTracks() {
    editor::PreviewPanel* panel = window_->previewPanel();
    auto* text = panel->findChild<QLineEdit*>(QStringLiteral("previewText"));
    QVERIFY(text);
    text->setFocus();
    QTest::keyClicks(text, QStringLiteral("Hello, and welcome! Here is the form you need."));
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("previewSpeak")), Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return panel->preview()->player() != nullptr; }, 60000));
    const pipeline::Schedule& schedule = *panel->preview()->schedule();
    QCOMPARE(schedule.words.size(), std::size_t(9));
    QVERIFY(panel->playing());  // it plays as soon as it is ready
    QVERIFY(QTest::qWaitFor([&] { return panel->timeline()->time() > 0.2; }, 20000));
    // The life layer's own saccades and accents are drawn on the head-and-gaze track, and a
    // look-away's tick is there to see.
    const player::Life& life = panel->preview()->player()->life();
    QVERIFY(!life.saccades().empty() && !life.accents().empty());
    QCOMPARE(panel->timeline()->lifeMarks(), life.saccades().size() + life.accents().size());
    const auto away = std::find_if(life.saccades().begin(), life.saccades().end(), [](const auto& s) { return s.lookAway; });
    QVERIFY(away != life.saccades().end());
    const QImage track = panel->timeline()->grab().toImage();
    const QColor tick = track.pixelColor(int(std::lround(panel->timeline()->xOf(away->start))), int(panel->timeline()->lifeTickY()));
    QVERIFY2(tick.blue() > tick.red() + 60, qPrintable(QString("the look-away's tick is %1").arg(tick.name())));

    const auto form = std::find_if(schedule.words.begin(), schedule.words.end(), [](const auto& w) { return w.text == "form"; });
    QVERIFY(form != schedule.words.end());
    const speech::VisemeSegment* m = nullptr;
    const speech::VisemeSegment* vowel = nullptr;
    for (const auto& v : schedule.visemes) {
      if (v.viseme == 1 && v.start >= form->start - 0.05 && v.end <= form->end + 0.05) m = &v;
      // The longest of the finals (the vowels, 9–19 in Table 1).
      if (v.viseme >= 9 && v.viseme <= 19 && (!vowel || v.end - v.start > vowel->end - vowel->start)) vowel = &v;
    }
    QVERIFY2(m, "no b-p-m viseme in 'form'");
    QVERIFY2(vowel, "no vowel in the sentence");
    const std::size_t face = document()->faceMesh();
    auto lipGap = [&] {
      const auto& positions = viewport()->frame().meshes[face].positions;
      return glm::distance(positions[*document()->avatar().findLandmark("upper_lip_center")->vertex],
                           positions[*document()->avatar().findLandmark("lower_lip_center")->vertex]);
    };
    editor::TimelineView* timeline = panel->timeline();
    const int y = timeline->height() / 2;
    QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(int(timeline->xOf(0.5 * (m->start + m->end))), y));
    QVERIFY(!panel->playing());  // scrubbing stops playback
    const float closed = lipGap();
    QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(int(timeline->xOf(0.5 * (vowel->start + vowel->end))), y));
    const float open = lipGap();
    QVERIFY2(open > closed + 0.004f, qPrintable(QStringLiteral("lips %1 m apart on the m, %2 m on the vowel").arg(closed).arg(open)));
    QVERIFY2(closed < 0.004f, qPrintable(QString::number(closed)));
    // Leaving the preview gives the editing pose back.
    panel->stop();
    QVERIFY(lipGap() < open);
  }

  // A recording of the typed sentence (alsa-utils' real voice) is performed in place of the
  // voice: its words as heard, its sound, the lips on it; without typed words it is refused.
  void aRecordingIsPerformedLipSyncedFromTheText() {
    editor::PreviewPanel* panel = window_->previewPanel();
    auto* text = panel->findChild<QLineEdit*>(QStringLiteral("previewText"));
    QVERIFY(panel->findChild<QPushButton*>(QStringLiteral("previewRecording")));
    const QString typed = text->text();  // the sentence the tests after this one speak
    text->clear();
    QVERIFY(!panel->speakRecording(QStringLiteral("/usr/share/sounds/alsa/Front_Left.wav")));
    text->setText(QStringLiteral("Front left"));
    QVERIFY(panel->speakRecording(QStringLiteral("/usr/share/sounds/alsa/Front_Left.wav")));
    QVERIFY(QTest::qWaitFor([&] { return !panel->preview()->busy(); }, 60000));
    QVERIFY(panel->preview()->player());
    const pipeline::Schedule& schedule = *panel->preview()->schedule();
    QCOMPARE(schedule.words.size(), std::size_t(2));
    QCOMPARE(schedule.words[1].text, std::string("left"));
    QVERIFY(std::abs(panel->preview()->audio()->duration() - 1.48) < 0.05);  // the recording's own length
    QVERIFY(std::any_of(schedule.visemes.begin(), schedule.visemes.end(), [](const auto& v) { return v.viseme == 2; }));  // the f
    panel->stop();
    text->setText(typed);
  }

  // With a unit database of the sample gestures, the greeting is spliced onto the body: at its
  // stroke a hand is up, far above where it hangs at rest.
  void thePreviewSplicesGesturesFromAUnitDatabase() {
    const body::Rig& rig = *document()->rig();
    const fs::path file = fs::path(dir_.path().toStdString()) / "preview-gestures.db";
    {
      auto db = motiondb::Database::create(file, "makehuman", rig.skeleton, document()->avatar().jointMaps());
      QVERIFY2(db, db ? "" : db.error().message.c_str());
      for (const auto& entry : fs::directory_iterator(test::sourcePath("samples/motions"))) {
        if (entry.path().extension() != ".xml") continue;
        auto clip = motiondb::authoredClip(*db, entry.path());
        QVERIFY2(clip, clip ? "" : clip.error().message.c_str());
        QVERIFY(db->importClip(*clip));
      }
      QVERIFY(db->buildGraph({}));
    }
    editor::PreviewPanel* panel = window_->previewPanel();
    panel->setMotionDatabase(QString::fromStdString(file.string()));
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("previewSpeak")), Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return !panel->preview()->busy(); }, 60000));
    QVERIFY(panel->preview()->player() && panel->preview()->player()->bodyLanguage());
    const pipeline::Schedule& schedule = *panel->preview()->schedule();
    const auto greeting = std::find_if(schedule.gestures.begin(), schedule.gestures.end(),
                                       [](const auto& g) { return g.kind == "greeting"; });
    QVERIFY2(greeting != schedule.gestures.end(), "no greeting on 'Hello'");

    const std::size_t skin = *document()->avatar().meshIndex(rig.mesh);
    const auto& rest = document()->avatar().meshAt(skin)->mesh.positions;
    auto nearest = [&](const glm::vec3& p) {
      std::size_t best = 0;
      for (std::size_t v = 0; v < rest.size(); ++v)
        if (glm::distance(rest[v], p) < glm::distance(rest[best], p)) best = v;
      return best;
    };
    const std::size_t left = nearest(document()->markers().at("wrist_left")), right = nearest(document()->markers().at("wrist_right"));
    panel->seek(greeting->stroke);
    const auto& posed = viewport()->frame().meshes[skin].positions;
    const float raised = std::max(posed[left].y - rest[left].y, posed[right].y - rest[right].y);
    QVERIFY2(raised > 0.15f, qPrintable(QStringLiteral("the higher wrist rose %1 m at the greeting's stroke").arg(raised)));
    // Every spliced stroke landed on its word (within a frame), as the timeline marks it.
    QVERIFY(panel->preview()->player()->bodyLanguage());
    QCOMPARE(panel->timeline()->missedStrokes(), 0);
    // Rendered to an mp4 with its sound, through the recorder `avatara say` uses.
    const QString video = QDir(dir_.path()).filePath(QStringLiteral("preview.mp4"));
    const Status rendered = panel->renderVideo(video, 240, 240);
    QVERIFY2(rendered.ok(), rendered.ok() ? "" : rendered.error().message.c_str());
    const test::Media media = test::probeMedia(video);
    QCOMPARE(media.videoFrames, int(panel->preview()->player()->frameCount(30.0)));
    QVERIFY2(media.audioDuration > 2.0, qPrintable(QString::number(media.audioDuration)));
    panel->setMotionDatabase({});
    panel->stop();
  }

  void saveAsPutsTheEditsInACopyAndLeavesTheOriginal() {
    // The killed child's window took the activation under bare Xvfb: shortcuts need it back.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    const fs::path avatar = copySamples(dir_, "save-as");
    QVERIFY(window_->openFile(QString::fromStdString(avatar.string())));
    const std::string layoutBefore = readAll(layoutOf(avatar)), descriptionBefore = readAll(avatar);
    auto setElasticity = [&](const QString& value) {
      window_->state()->selectMuscle("zygomatic_major_left");
      auto* k = window_->findChild<QDoubleSpinBox*>(QStringLiteral("elasticity"));
      QVERIFY(k);
      k->setFocus();
      k->selectAll();
      QTest::keyClicks(k, value);
      QTest::keyClick(k, Qt::Key_Return);
    };
    setElasticity(QStringLiteral("0.0051"));
    QVERIFY(document()->isModified());

    const fs::path copy = fs::path(dir_.path().toStdString()) / "elsewhere/avatars/mine.xml";
    QVERIFY(window_->saveAs(QString::fromStdString(copy.string())));
    QVERIFY(!document()->isModified());
    QCOMPARE(document()->descriptionPath(), copy);
    QCOMPARE(document()->layoutPath(), layoutOf(copy));
    QCOMPARE(readAll(layoutOf(avatar)), layoutBefore);
    QCOMPARE(readAll(avatar), descriptionBefore);
    auto saved = face::loadMuscleLayout(layoutOf(copy));
    QVERIFY(saved.ok());
    auto elasticityIn = [](const face::MuscleLayout& layout) {
      for (const auto& spec : layout.linear)
        if (spec.muscle.name == "zygomatic_major_left") return spec.muscle.elasticity;
      return -1.0f;
    };
    QVERIFY(std::abs(elasticityIn(*saved) - 0.0051f) < 1e-6f);

    // Later saves go to the copy too; the copy opens on its own.
    setElasticity(QStringLiteral("0.0047"));
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    QVERIFY(!document()->isModified());
    QCOMPARE(readAll(layoutOf(avatar)), layoutBefore);
    QVERIFY(window_->openFile(QString::fromStdString(copy.string())));
    QCOMPARE(window_->issuesPanel()->count(), 0);
    QVERIFY(std::abs(document()->findLinear("zygomatic_major_left")->muscle.elasticity - 0.0047f) < 1e-6f);
  }

  // File > Export writes what `avatara export` writes; the package then opens in the editor,
  // and Save As turns it back into a folder.
  void exportWritesAPackageAndGltfThatOpenAgain() {
    const fs::path avatar = copySamples(dir_, "export");
    QVERIFY(window_->openFile(QString::fromStdString(avatar.string())));
    const QString package = dir_.filePath("export/sample.avatara"), glb = dir_.filePath("export/sample.glb");
    QVERIFY(window_->exportTo(package));
    QVERIFY(window_->exportTo(glb));
    QVERIFY(QFileInfo(glb).size() > 1000000);
    auto info = package::readPackageInfo(package.toStdString());
    QVERIFY2(info.ok(), info.ok() ? "" : info.error().message.c_str());
    QVERIFY(info->entries.size() > 10);

    QVERIFY(window_->openFile(package));
    QCOMPARE(window_->issuesPanel()->count(), 0);
    QVERIFY(QString::fromStdString(document()->descriptionPath().string()).startsWith(package));
    QVERIFY(document()->findLinear("zygomatic_major_left"));
    const fs::path folder = fs::path(dir_.path().toStdString()) / "export/unpacked/avatar.xml";
    QVERIFY(window_->saveAs(QString::fromStdString(folder.string())));
    QVERIFY(fs::exists(folder) && fs::exists(folder.parent_path() / "face/muscles.xml"));
    QVERIFY(window_->openFile(QString::fromStdString(folder.string())));
    QCOMPARE(window_->issuesPanel()->count(), 0);
  }

  void cleanupTestCase() {
    if (window_ && window_->document() && window_->document()->isModified()) {
      answerNextMessageBox(QStringLiteral("Discard"));
    }
    window_.reset();
  }
};

// The child of aKilledEditorsChangesAreRecovered: edits as a user, waits for the autosave, and
// dies without saving.
static int editThenDie(const QString& avatar) {
  MainWindow window(editor::EditorOptions{1});
  window.show();
  window.activateWindow();
  if (!QTest::qWaitForWindowActive(&window) || !window.openFile(avatar)) return 3;
  window.state()->selectMuscle("zygomatic_major_left");
  auto* k = window.findChild<QDoubleSpinBox*>(QStringLiteral("elasticity"));
  if (!k) return 4;
  k->setFocus();
  k->selectAll();
  QTest::keyClicks(k, QStringLiteral("0.0042"));
  QTest::keyClick(k, Qt::Key_Return);
  if (!window.document()->isModified()) return 5;
  // And a marker dragged up in the body view.
  QTest::keyClick(&window, Qt::Key_K);
  QTest::keyClick(&window, Qt::Key_3);
  const auto wrist = window.viewport()->project(window.document()->markers().at("wrist_left"));
  if (!wrist) return 8;
  QTest::mousePress(window.viewport(), Qt::LeftButton, {}, wrist->toPoint());
  QTest::mouseMove(window.viewport(), (*wrist + QPointF(0, -4)).toPoint());
  QTest::mouseRelease(window.viewport(), Qt::LeftButton, {}, (*wrist + QPointF(0, -8)).toPoint());
  const std::string recovery = window.document()->recoveryPath().string();
  const std::string descriptionRecovery = window.document()->descriptionRecoveryPath().string();
  if (!QTest::qWaitFor([&] { return fs::exists(recovery) && fs::exists(descriptionRecovery); }, 30000)) return 6;
  std::raise(SIGKILL);
  return 7;
}

int main(int argc, char** argv) {
  editor::prepareApplication();
  QApplication app(argc, argv);
  const QString child = qEnvironmentVariable("AVATARA_EDITOR_TEST_CHILD");
  if (!child.isEmpty()) return editThenDie(child);
  TestEditor test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_editor.moc"
