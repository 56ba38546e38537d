#include "editor/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include "editor/commands/remove_muscle_command.h"
#include "editor/commands/recover_command.h"
#include "editor/document/avatar_document.h"
#include "editor/document/motion_document.h"
#include "editor/panels/annotation_panel.h"
#include "editor/panels/clips_panel.h"
#include "editor/panels/transitions_panel.h"
#include "editor/panels/expression_panel.h"
#include "editor/panels/issues_panel.h"
#include "editor/panels/preview_panel.h"
#include "editor/panels/muscle_panel.h"
#include "editor/panels/region_panel.h"
#include "editor/panels/rotator_panel.h"
#include "editor/tools/landmark_tool.h"
#include "editor/tools/marker_tool.h"
#include "editor/tools/muscle_tool.h"
#include "editor/tools/pivot_tool.h"
#include "editor/tools/sphincter_tool.h"
#include "editor/tools/region_brush_tool.h"
#include "editor/tools/region_shape_tool.h"
#include "editor/tools/select_tool.h"
#include "editor/tools/tool.h"
#include "editor/tools/tool_manager.h"
#include "editor/viewport/viewport.h"
#include "package/package.h"
#include "plugins/assimp/assimp_importer.h"
#include "plugins/gltf/gltf_export.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/body/rig.h"
#include "runtime/face/symmetry_report.h"
#include "runtime/model/level_of_detail.h"

namespace avatara::editor {

MainWindow::MainWindow(EditorOptions options, QWidget* parent)
    : QMainWindow(parent),
      options_(options),
      tools_(new ToolManager(this)),
      undoGroup_(new QUndoGroup(this)),
      autosaveTimer_(new QTimer(this)),
      hover_(new QLabel),
      level_(new QLabel) {
  setObjectName(QStringLiteral("MainWindow"));
  tools_->add(std::make_unique<SelectTool>());
  tools_->add(std::make_unique<MuscleTool>());
  tools_->add(std::make_unique<RegionBrushTool>());
  tools_->add(std::make_unique<RegionShapeTool>());
  tools_->add(std::make_unique<SphincterTool>());
  tools_->add(std::make_unique<PivotTool>());
  tools_->add(std::make_unique<MarkerTool>());
  tools_->add(std::make_unique<LandmarkTool>());
  viewport_ = new Viewport(ToolContext{nullptr, &state_, nullptr}, tools_);
  viewport_->setObjectName(QStringLiteral("viewport"));
  setCentralWidget(viewport_);
  createDocks();
  createActions();
  statusBar()->addPermanentWidget(hover_);
  level_->setObjectName(QStringLiteral("levelOfDetail"));
  statusBar()->addPermanentWidget(level_);
  connect(viewport_, &Viewport::levelShown, this, [this](int level, qulonglong triangles) {
    level_->setText(level == 0 ? tr("Whole mesh, %L1 triangles").arg(triangles)
                               : tr("Level of detail %1 (%2 %), %L3 triangles")
                                     .arg(level)
                                     .arg(int(model::kLevelShares[std::size_t(level)] * 100.0f + 0.5f))
                                     .arg(triangles));
  });
  connect(viewport_, &Viewport::hovered, hover_, &QLabel::setText);
  connect(tools_, &ToolManager::currentChanged, this, [this](Tool*, Tool* current) {
    if (current) statusBar()->showMessage(current->statusText());
  });
  // Autosave after a minute without edits, not a minute after the first one: an animator
  // dragging a handle is not interrupted by a write.
  autosaveTimer_->setSingleShot(true);
  autosaveTimer_->setInterval(options_.autosaveSeconds * 1000);
  connect(autosaveTimer_, &QTimer::timeout, this, &MainWindow::autosave);
  setAcceptDrops(true);
  resize(1400, 900);
  updateTitle();
}

MainWindow::~MainWindow() {
  // The views hold pointers into the document and the state: detach them before those go.
  if (document_) undoGroup_->removeStack(document_->undoStack());
  setDocument(nullptr);
  setMotionDocument(nullptr);
}

void MainWindow::createDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* widget, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(widget);
    addDockWidget(area, d);
    return d;
  };
  musclePanel_ = new MusclePanel(&state_);
  regionPanel_ = new RegionPanel(&state_);
  rotatorPanel_ = new RotatorPanel(&state_);
  expressionPanel_ = new ExpressionPanel(&state_);
  issuesPanel_ = new IssuesPanel;
  previewPanel_ = new PreviewPanel(viewport_);
  clipsPanel_ = new ClipsPanel;
  annotationPanel_ = new AnnotationPanel(viewport_);
  transitionsPanel_ = new TransitionsPanel(viewport_);
  auto* muscles = dock(tr("Muscles"), QStringLiteral("musclesDock"), musclePanel_, Qt::RightDockWidgetArea);
  auto* regions = dock(tr("Regions"), QStringLiteral("regionsDock"), regionPanel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(muscles, regions);
  auto* rotators = dock(tr("Rotators"), QStringLiteral("rotatorsDock"), rotatorPanel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(regions, rotators);
  muscles->raise();
  dock(tr("Face"), QStringLiteral("faceDock"), expressionPanel_, Qt::LeftDockWidgetArea);
  issuesDock_ = dock(tr("Issues"), QStringLiteral("issuesDock"), issuesPanel_, Qt::BottomDockWidgetArea);
  auto* history = new QUndoView(undoGroup_);
  history->setObjectName(QStringLiteral("history"));
  history->setEmptyLabel(tr("<opened>"));
  auto* historyDock = dock(tr("History"), QStringLiteral("historyDock"), history, Qt::BottomDockWidgetArea);
  tabifyDockWidget(issuesDock_, historyDock);
  auto* previewDock = dock(tr("Preview"), QStringLiteral("previewDock"), previewPanel_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(historyDock, previewDock);
  auto* annotationDock = dock(tr("Annotation"), QStringLiteral("annotationDock"), annotationPanel_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(previewDock, annotationDock);
  auto* transitionsDock = dock(tr("Transitions"), QStringLiteral("transitionsDock"), transitionsPanel_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(annotationDock, transitionsDock);
  previewDock->raise();
  auto* clipsDock = dock(tr("Clips"), QStringLiteral("clipsDock"), clipsPanel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(rotators, clipsDock);
  connect(clipsPanel_, &ClipsPanel::clipChosen, this, [this, annotationDock](long long clip) {
    annotationPanel_->setClip(clip);
    transitionsPanel_->setUnit(clip, annotationPanel_->selectedUnit());
    if (clip) annotationDock->raise();
  });
  const auto unitChosen = [this](long long unit) { transitionsPanel_->setUnit(annotationPanel_->clip(), unit); };
  connect(clipsPanel_, &ClipsPanel::unitChosen, this, unitChosen);
  connect(annotationPanel_, &AnnotationPanel::unitSelected, this, unitChosen);
  connect(clipsPanel_, &ClipsPanel::unitChosen, annotationPanel_, &AnnotationPanel::selectUnit);
  connect(annotationPanel_, &AnnotationPanel::unitSelected, clipsPanel_, &ClipsPanel::selectUnit);
  connect(clipsPanel_, &ClipsPanel::openRequested, this, [this] {
    const QString name = QFileDialog::getOpenFileName(this, tr("Open unit database"), QString(), tr("Unit databases (*.db)"));
    if (!name.isEmpty()) openMotionDatabase(name);
  });
  connect(clipsPanel_, &ClipsPanel::createRequested, this, [this] {
    const QString name = QFileDialog::getSaveFileName(this, tr("New unit database"), QString(), tr("Unit databases (*.db)"));
    if (!name.isEmpty()) newMotionDatabase(name.endsWith(QLatin1String(".db")) ? name : name + QStringLiteral(".db"));
  });
  connect(clipsPanel_, &ClipsPanel::problem, this, [this](const QString& message) {
    if (!message.isEmpty()) statusBar()->showMessage(message, 8000);
  });
  // Undo acts on what the user works on: the unit database while the focus is in its docks,
  // the avatar elsewhere.
  connect(qApp, &QApplication::focusChanged, this, [this, clipsDock, annotationDock](QWidget*, QWidget* now) {
    if (!now) return;
    const bool inMotion = clipsDock->isAncestorOf(now) || annotationDock->isAncestorOf(now) || transitionsPanel_->isAncestorOf(now);
    QUndoStack* stack = inMotion ? (motion_ ? motion_->undoStack() : nullptr)
                                 : (document_ && isAncestorOf(now) ? document_->undoStack() : nullptr);
    // Focus moves while documents come and go: only a stack the group holds may become active.
    if (stack && undoGroup_->stacks().contains(stack)) undoGroup_->setActiveStack(stack);
  });
  // The view gets the height; the issues and the history need a few lines.
  resizeDocks({issuesDock_}, {200}, Qt::Vertical);
  resizeDocks({muscles, findChild<QDockWidget*>(QStringLiteral("faceDock"))}, {340, 300}, Qt::Horizontal);
  // Painting works on the regions dock's selection: show it with the brush.
  connect(tools_, &ToolManager::currentChanged, this, [regions, rotators](Tool*, Tool* current) {
    if (current && (current->id() == QLatin1String("brush") || current->id() == QLatin1String("shape"))) regions->raise();
    if (current && (current->id() == QLatin1String("pivot") || current->id() == QLatin1String("sphincter"))) rotators->raise();
  });
  connect(issuesPanel_, &IssuesPanel::issuesChanged, this, [this](int count) {
    issuesDock_->setWindowTitle(count ? tr("Issues (%1)").arg(count) : tr("Issues"));
    if (count) issuesDock_->raise();
  });
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open…"), this, [this] {
    const QString name = QFileDialog::getOpenFileName(this, tr("Open avatar"), QString(), tr("Avatars (*.xml *.avatara);;Avatar descriptions (*.xml);;Avatara packages (*.avatara)"));
    if (!name.isEmpty()) openFile(name);
  });
  open->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
  QAction* saveAction = file->addAction(tr("&Save"), this, [this] { save(); });
  saveAction->setShortcut(QKeySequence::Save);
  QAction* saveAsAction = file->addAction(tr("Save &As…"), this, [this] {
    if (!document_) return;
    const QString name = QFileDialog::getSaveFileName(
        this, tr("Save avatar as"), QString::fromStdString(document_->descriptionPath().parent_path().string()),
        tr("Avatar descriptions (*.xml)"));
    if (!name.isEmpty()) saveAs(name.endsWith(QLatin1String(".xml")) ? name : name + QStringLiteral(".xml"));
  });
  saveAsAction->setShortcut(QKeySequence::SaveAs);
  file->addAction(tr("&Export…"), this, [this] {
    if (!document_) return;
    QString filter;
    const QString name = QFileDialog::getSaveFileName(
        this, tr("Export avatar"), QString::fromStdString(document_->descriptionPath().parent_path().string()),
        tr("Avatara package (*.avatara);;glTF 2.0 binary (*.glb);;VRM 1.0 (*.vrm)"), &filter);
    if (name.isEmpty()) return;
    // The extension the chosen filter names, when the name gives none.
    const QString extension = filter.section(QLatin1String("*"), 1, 1).section(QLatin1Char(')'), 0, 0);
    exportTo(QFileInfo(name).suffix().isEmpty() ? name + extension : name);
  });
  file->addSeparator();
  file->addAction(tr("Open &Unit Database…"), this, [this] { emit clipsPanel_->openRequested(); });
  file->addAction(tr("&New Unit Database…"), this, [this] { emit clipsPanel_->createRequested(); });
  file->addSeparator();
  QAction* close = file->addAction(tr("&Close"), this, [this] { closeDocument(); });
  close->setShortcut(QKeySequence::Close);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoGroup_->createUndoAction(this);
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoGroup_->createRedoAction(this);
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QAction* remove = edit->addAction(tr("&Delete Muscle"), this, [this] {
    if (!document_) return;
    if (const auto owner = document_->ownerOf(state_.selectedMuscle())) {
      document_->undoStack()->push(new RemoveMuscleCommand(document_.get(), *document_->findLinear(owner->name)));
      state_.selectMuscle({});
    }
  });
  remove->setShortcut(QKeySequence::Delete);
  QAction* deselect = edit->addAction(tr("Select &None"), this, [this] {
    if (auto* tool = dynamic_cast<MuscleTool*>(tools_->find(QStringLiteral("muscle")))) tool->cancel();
    state_.selectMuscle({});
    viewport_->update();
  });
  deselect->setShortcut(Qt::Key_Escape);
  edit->addSeparator();
  QAction* refit = edit->addAction(tr("Refit Skeleton to Markers"), this, [this] {
    if (!document_) return;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const Status fitted = document_->refit();
    QApplication::restoreOverrideCursor();
    if (!fitted) QMessageBox::warning(this, tr("Refit skeleton"), QString::fromStdString(fitted.error().message));
    else statusBar()->showMessage(tr("The biped was fitted to the markers and the skin weights recomputed"), 4000);
  });
  refit->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  const std::pair<QString, ViewPreset> presets[] = {{tr("&Face"), ViewPreset::Face}, {tr("&Bust"), ViewPreset::Bust},
                                                    {tr("Bod&y"), ViewPreset::Body}, {tr("&Left"), ViewPreset::Left},
                                                    {tr("&Right"), ViewPreset::Right}};
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName(QStringLiteral("toolBar"));
  int key = Qt::Key_1;
  for (const auto& [name, preset] : presets) {
    QAction* a = view->addAction(name, this, [this, p = preset] { viewport_->setPreset(p); });
    a->setShortcut(QKeySequence(key++));
  }
  view->addSeparator();
  QAction* frame = view->addAction(tr("Frame &Selected"), this, [this] { viewport_->frameSelected(); });
  frame->setShortcut(Qt::Key_F);
  QAction* wire = view->addAction(tr("&Wireframe"));
  wire->setCheckable(true);
  wire->setShortcut(Qt::Key_W);
  connect(wire, &QAction::toggled, viewport_, &Viewport::setWireframe);
  QAction* influence = view->addAction(tr("Muscle &Influence"));
  influence->setCheckable(true);
  influence->setChecked(state_.influenceOverlay());
  influence->setShortcut(Qt::Key_I);
  connect(influence, &QAction::toggled, &state_, &EditorState::setInfluenceOverlay);

  // What the avatar looks like far away: the levels the runtime draws there (the editing stays
  // on the whole mesh).
  QMenu* levels = view->addMenu(tr("Level of &Detail"));
  auto* levelGroup = new QActionGroup(levels);
  const std::pair<QString, int> levelChoices[] = {{tr("&Whole Mesh"), 0},
                                                  {tr("Level &1 (50 %)"), 1},
                                                  {tr("Level &2 (25 %)"), 2},
                                                  {tr("Level &3 (10 %)"), 3},
                                                  {tr("&Automatic (by Size in the View)"), Viewport::kAutomaticLevel}};
  for (const auto& [name, level] : levelChoices) {
    QAction* a = levels->addAction(name, this, [this, l = level] { viewport_->setLevelOfDetail(l); });
    a->setCheckable(true);
    a->setChecked(level == 0);
    a->setObjectName(QStringLiteral("levelOfDetail%1").arg(level < 0 ? QStringLiteral("Auto") : QString::number(level)));
    levelGroup->addAction(a);
  }

  view->addSeparator();
  QAction* symmetry = view->addAction(tr("S&ymmetry Report"), this, &MainWindow::showSymmetryReport);
  symmetry->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));

  QMenu* toolsMenu = menuBar()->addMenu(tr("&Tools"));
  for (QAction* a : tools_->actions()) {
    toolsMenu->addAction(a);
    bar->addAction(a);
  }
  bar->addSeparator();
  bar->addAction(undo);
  bar->addAction(redo);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* keys = help->addAction(tr("&Keyboard Shortcuts"), this, &MainWindow::showShortcuts);
  keys->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Slash));
  // Every action is the window's, so its shortcut works wherever the focus is.
  for (QMenu* menu : {file, edit, view, toolsMenu, help}) addActions(menu->actions());
}

void MainWindow::showSymmetryReport() {
  if (!document_) return;
  const auto report = face::symmetryReport(document_->layout());
  auto* dialog = new QDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setObjectName(QStringLiteral("symmetryReport"));
  dialog->setWindowTitle(tr("Symmetry Report"));
  auto* table = new QTableWidget(0, 3);
  table->setHorizontalHeaderLabels({tr("Element"), tr("Partner"), tr("Difference")});
  table->horizontalHeader()->setStretchLastSection(true);
  table->verticalHeader()->hide();
  for (const face::SymmetryDifference& d : report) {
    const int row = table->rowCount();
    table->insertRow(row);
    table->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(d.element)));
    table->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(d.partner)));
    table->setItem(row, 2, new QTableWidgetItem(QString::fromStdString(d.what)));
  }
  table->resizeColumnsToContents();
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(new QLabel(report.empty() ? tr("Every muscle, rotator and region mirrors its partner.")
                                              : tr("%n difference(s) between the sides of the face:", nullptr, int(report.size()))));
  layout->addWidget(table);
  dialog->resize(720, 400);
  dialog->show();
}

void MainWindow::showShortcuts() {
  auto* dialog = new QDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setObjectName(QStringLiteral("shortcuts"));
  dialog->setWindowTitle(tr("Keyboard Shortcuts"));
  auto* table = new QTableWidget(0, 2);
  table->setHorizontalHeaderLabels({tr("Action"), tr("Shortcut")});
  table->horizontalHeader()->setStretchLastSection(true);
  table->verticalHeader()->hide();
  for (QAction* a : actions()) {
    if (a->text().isEmpty() || a->shortcut().isEmpty()) continue;
    const int row = table->rowCount();
    table->insertRow(row);
    table->setItem(row, 0, new QTableWidgetItem(a->text().remove(QLatin1Char('&'))));
    table->setItem(row, 1, new QTableWidgetItem(a->shortcut().toString(QKeySequence::NativeText)));
  }
  table->resizeColumnsToContents();
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(table);
  dialog->resize(460, 520);
  dialog->show();
}

bool MainWindow::openFile(const QString& file) {
  if (!closeDocument()) return false;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  auto opened = AvatarDocument::open(file.toStdString());
  QApplication::restoreOverrideCursor();
  if (!opened) {
    issuesPanel_->setDocument(nullptr);
    issuesPanel_->showLoadError(opened.error().message);
    statusBar()->showMessage(tr("Could not open %1").arg(file));
    return false;
  }
  setDocument(std::move(opened).value());
  rememberRecent(QFileInfo(file).absoluteFilePath());
  offerRecovery();
  // A package that carries a unit database opens it too (read-only, as the package is).
  if (auto packaged = package::packagedMotionDatabase(file.toStdString()); packaged && !motion_)
    openMotionDatabase(QString::fromStdString(packaged->string()));
  return true;
}

void MainWindow::setDocument(std::unique_ptr<AvatarDocument> document) {
  // The views let go of the old document before it goes.
  viewport_->setDocument(nullptr);
  musclePanel_->setDocument(nullptr);
  regionPanel_->setDocument(nullptr);
  rotatorPanel_->setDocument(nullptr);
  expressionPanel_->setDocument(nullptr);
  issuesPanel_->setDocument(nullptr);
  previewPanel_->setDocument(nullptr);
  state_.selectMuscle({});
  state_.selectRegion({});
  state_.clearPreview();
  document_ = std::move(document);
  AvatarDocument* d = document_.get();
  if (d) {
    undoGroup_->addStack(d->undoStack());
    undoGroup_->setActiveStack(d->undoStack());
    connect(d, &AvatarDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(d->undoStack(), &QUndoStack::indexChanged, this, [this] {
      if (document_ && document_->isModified()) autosaveTimer_->start();
    });
  }
  viewport_->setDocument(d);
  musclePanel_->setDocument(d);
  regionPanel_->setDocument(d);
  rotatorPanel_->setDocument(d);
  expressionPanel_->setDocument(d);
  issuesPanel_->setDocument(d);
  previewPanel_->setDocument(d);
  clipsPanel_->setAvatarDocument(d);
  annotationPanel_->setAvatarDocument(d);
  transitionsPanel_->setAvatarDocument(d);
  updateTitle();
}

void MainWindow::setMotionDocument(std::unique_ptr<MotionDocument> document) {
  annotationPanel_->setDocument(nullptr);
  transitionsPanel_->setDocument(nullptr);
  clipsPanel_->setDocument(nullptr);
  if (motion_) undoGroup_->removeStack(motion_->undoStack());
  motion_ = std::move(document);
  if (motion_) {
    undoGroup_->addStack(motion_->undoStack());
    undoGroup_->setActiveStack(motion_->undoStack());
    // The preview splices its gestures from the database being annotated.
    previewPanel_->setMotionDatabase(motion_->fileName());
  }
  annotationPanel_->setDocument(motion_.get());
  transitionsPanel_->setDocument(motion_.get());
  clipsPanel_->setDocument(motion_.get());
  if (motion_) annotationPanel_->setClip(clipsPanel_->currentClip());
}

bool MainWindow::openMotionDatabase(const QString& file) {
  QString error;
  auto opened = MotionDocument::open(file, &error);
  if (!opened) {
    statusBar()->showMessage(error, 8000);
    issuesPanel_->showLoadError(error.toStdString());
    return false;
  }
  setMotionDocument(std::move(opened));
  if (!motion_->readOnlyReason().isEmpty()) statusBar()->showMessage(motion_->readOnlyReason(), 8000);
  return true;
}

bool MainWindow::newMotionDatabase(const QString& file) {
  const body::Rig* rig = document_ ? document_->avatar().rig() : nullptr;
  if (!rig) {
    statusBar()->showMessage(tr("Open an avatar with a skeleton first: a unit database stores clips on its biped"), 8000);
    return false;
  }
  const std::filesystem::path description = document_->descriptionPath();
  auto made = motiondb::Database::create(file.toStdString(), description.parent_path().filename().string(), rig->skeleton,
                                         document_->avatar().jointMaps());
  if (!made) {
    statusBar()->showMessage(QString::fromStdString(made.error().message), 8000);
    issuesPanel_->showLoadError(made.error().message);
    return false;
  }
  return openMotionDatabase(file);
}

void MainWindow::offerRecovery() {
  auto recovered = document_->pendingRecovery();
  if (recovered.empty()) return;
  QMessageBox ask(QMessageBox::Question, tr("Recover unsaved changes?"),
                  tr("The editor stopped with unsaved changes to %1. Recover them?\n\nThey were kept in %2.")
                      .arg(QString::fromStdString(document_->layoutPath().filename().string()),
                           QString::fromStdString(document_->recoveryPath().string())),
                  QMessageBox::NoButton, this);
  ask.setObjectName(QStringLiteral("recoverQuestion"));
  QPushButton* recover = ask.addButton(tr("Recover"), QMessageBox::AcceptRole);
  ask.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  ask.exec();
  if (ask.clickedButton() == static_cast<QAbstractButton*>(recover)) {
    document_->undoStack()->push(new RecoverCommand(document_.get(), std::move(recovered)));
  } else {
    document_->discardRecovery();
  }
}

bool MainWindow::save() {
  if (!document_) return false;
  if (Status saved = document_->save(); !saved) {
    QMessageBox::warning(this, tr("Save"), QString::fromStdString(saved.error().message));
    return false;
  }
  autosaveTimer_->stop();
  statusBar()->showMessage(tr("Saved %1").arg(QString::fromStdString(document_->layoutPath().string())), 4000);
  return true;
}

bool MainWindow::exportTo(const QString& file) {
  if (!document_) return false;
  const QString suffix = QFileInfo(file).suffix().toLower();
  if (suffix != QLatin1String("avatara") && suffix != QLatin1String("glb") && suffix != QLatin1String("vrm")) {
    QMessageBox::warning(this, tr("Export"), tr("%1: export to an .avatara, .glb or .vrm file").arg(file));
    return false;
  }
  // The export is of the avatar's files, as `avatara export` makes it: unsaved edits go first.
  if (document_->isModified() && !save()) return false;
  QProgressDialog progress(tr("Exporting %1…").arg(QFileInfo(file).fileName()), QString(), 0, 100, this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(300);
  const auto report = [&](std::size_t done, std::size_t total) {
    progress.setMaximum(int(total));
    progress.setValue(int(done));
    QApplication::processEvents();
  };
  QApplication::setOverrideCursor(Qt::WaitCursor);
  Status written = success();
  const model::Avatar& avatar = document_->avatar();
  if (suffix == QLatin1String("avatara")) {
    // With the unit database that is open, as `avatara export --motion-db` packs it.
    const plugins::AssimpImporter importer;
    package::PackOptions options;
    options.progress = report;
    if (motion_) options.motionDatabase = motion_->database().file();
    auto packed = package::writePackage(avatar.description, file.toStdString(), importer, DataSearchPath::fromEnvironment(), options);
    if (!packed) written = packed.error();
  } else {
    const gltf::VrmMeta meta;
    auto face = face::loadFaceModel(avatar);
    auto glb = face ? gltf::writeGlb(avatar, &*face, file.toStdString(),
                                     {.progress = report, .vrm = suffix == QLatin1String("vrm") ? &meta : nullptr})
                    : Result<gltf::GltfSummary>(face.error());
    if (!glb) written = glb.error();
  }
  QApplication::restoreOverrideCursor();
  if (!written) {
    QMessageBox::warning(this, tr("Export"), QString::fromStdString(written.error().message));
    return false;
  }
  statusBar()->showMessage(tr("Exported %1").arg(file), 4000);
  return true;
}

bool MainWindow::saveAs(const QString& description) {
  if (!document_) return false;
  if (Status saved = document_->saveAs(description.toStdString()); !saved) {
    QMessageBox::warning(this, tr("Save As"), QString::fromStdString(saved.error().message));
    return false;
  }
  autosaveTimer_->stop();
  const QString path = QString::fromStdString(document_->descriptionPath().string());
  rememberRecent(path);
  updateTitle();
  statusBar()->showMessage(tr("Saved as %1").arg(path), 4000);
  return true;
}

bool MainWindow::closeDocument() {
  if (!document_) return true;
  if (document_->isModified()) {
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"),
                                              tr("Save the changes to %1?").arg(document_->displayName()),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save && !save()) return false;
  }
  autosaveTimer_->stop();
  document_->discardRecovery();  // saved, or knowingly discarded
  undoGroup_->removeStack(document_->undoStack());
  setDocument(nullptr);
  return true;
}

void MainWindow::autosave() {
  if (!document_ || !document_->isModified()) return;
  if (Status written = document_->writeRecovery(); !written)
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(written.error().message)));
  else
    statusBar()->showMessage(tr("Autosaved to %1").arg(QString::fromStdString(document_->recoveryPath().string())), 3000);
}

void MainWindow::updateTitle() {
  setWindowTitle(document_ ? QStringLiteral("%1[*] — Avatara Editor").arg(document_->displayName()) : tr("Avatara Editor"));
  setWindowModified(document_ && document_->isModified());
}

void MainWindow::rememberRecent(const QString& file) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  recent.removeAll(file);
  recent.prepend(file);
  while (recent.size() > 10) recent.removeLast();
  settings.setValue(QStringLiteral("recentFiles"), recent);
}

void MainWindow::fillRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& file : recent) recentMenu_->addAction(file, this, [this, file] { openFile(file); });
  if (recent.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (closeDocument()) event->accept();
  else event->ignore();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) openFile(urls.front().toLocalFile());
}

}  // namespace avatara::editor
