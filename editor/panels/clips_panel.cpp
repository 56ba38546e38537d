#include "editor/panels/clips_panel.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include "editor/annotation/clip_table_model.h"
#include "editor/annotation/unit_table_model.h"
#include "editor/document/background_write.h"
#include "editor/document/motion_document.h"
#include "motiondb/clip_import.h"
#include "motiondb/elan.h"
#include "plugins/assimp/assimp_clip_importer.h"

namespace avatara::editor {

namespace {

QTableView* makeTable(QAbstractItemModel* model, const QString& name) {
  auto* view = new QTableView;
  view->setObjectName(name);
  view->setModel(model);
  view->setSelectionBehavior(QAbstractItemView::SelectRows);
  view->setSelectionMode(QAbstractItemView::SingleSelection);
  view->verticalHeader()->hide();
  view->verticalHeader()->setDefaultSectionSize(view->fontMetrics().height() + 6);
  view->horizontalHeader()->setStretchLastSection(true);
  return view;
}

}  // namespace

ClipsPanel::ClipsPanel(QWidget* parent)
    : QWidget(parent),
      file_(new QLabel(tr("No unit database"))),
      message_(new QLabel),
      filter_(new QLineEdit),
      import_(new QPushButton(tr("Import…"))),
      exportEaf_(new QPushButton(tr("To ELAN…"))),
      importEaf_(new QPushButton(tr("From ELAN…"))),
      clips_(new ClipTableModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      units_(new UnitTableModel(this)) {
  auto* open = new QPushButton(tr("Open…"));
  auto* create = new QPushButton(tr("New…"));
  open->setObjectName(QStringLiteral("clipsOpen"));
  create->setObjectName(QStringLiteral("clipsNew"));
  import_->setObjectName(QStringLiteral("clipsImport"));
  exportEaf_->setObjectName(QStringLiteral("clipsExportEaf"));
  importEaf_->setObjectName(QStringLiteral("clipsImportEaf"));
  file_->setObjectName(QStringLiteral("clipsFile"));
  file_->setWordWrap(true);
  message_->setObjectName(QStringLiteral("clipsMessage"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b02020"));
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->hide();
  filter_->setObjectName(QStringLiteral("clipsFilter"));
  filter_->setPlaceholderText(tr("Filter clips: name, source, function…"));
  filter_->setClearButtonEnabled(true);
  proxy_->setSourceModel(clips_);
  proxy_->setFilterKeyColumn(-1);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  proxy_->setSortRole(Qt::EditRole);
  clipView_ = makeTable(proxy_, QStringLiteral("clipTable"));
  clipView_->setSortingEnabled(true);
  clipView_->sortByColumn(ClipTableModel::Id, Qt::AscendingOrder);
  unitView_ = makeTable(units_, QStringLiteral("unitTable"));
  unitView_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed | QAbstractItemView::AnyKeyPressed);

  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {open, create, import_, exportEaf_, importEaf_}) buttons->addWidget(b);
  buttons->addStretch();
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(clipView_);
  split->addWidget(unitView_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(file_);
  layout->addWidget(message_);
  layout->addWidget(filter_);
  layout->addWidget(split, 1);

  connect(open, &QPushButton::clicked, this, &ClipsPanel::openRequested);
  connect(create, &QPushButton::clicked, this, &ClipsPanel::createRequested);
  connect(filter_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);
  connect(import_, &QPushButton::clicked, this, [this] {
    const QStringList files = QFileDialog::getOpenFileNames(this, tr("Import clips"), QString(),
                                                            tr("Motion (*.bvh *.fbx *.gltf *.glb *.dae *.xml);;All files (*)"));
    if (!files.isEmpty()) importFiles(files);
  });
  connect(exportEaf_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export annotations to ELAN"), QString(), tr("ELAN (*.eaf)"));
    if (!file.isEmpty()) exportEaf(file.endsWith(QLatin1String(".eaf")) ? file : file + QStringLiteral(".eaf"));
  });
  connect(importEaf_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Import annotations from ELAN"), QString(), tr("ELAN (*.eaf)"));
    if (!file.isEmpty()) importEaf(file);
  });
  connect(clipView_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
    if (current.isValid()) chooseClip(proxy_->data(current, ClipTableModel::kClipIdRole).toLongLong());
  });
  connect(unitView_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
    if (current.isValid()) emit unitChosen(units_->data(current, UnitTableModel::kUnitIdRole).toLongLong());
  });
  updateState();
}

void ClipsPanel::setDocument(MotionDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  clip_ = 0;
  clips_->setDocument(document);
  units_->setDocument(document);
  report({});
  if (document_) {
    connect(document_, &MotionDocument::refused, this, &ClipsPanel::report);
    connect(document_, &MotionDocument::changedOutside, this, [this] { file_->setText(file_->text() + tr(" — updated from outside")); });
    connect(document_, &MotionDocument::clipsChanged, this, [this] {
      if (clip_ && !document_->clip(clip_)) chooseClip(0);
      else showChosenClip();
    });
    if (!document_->clips().empty()) chooseClip(document_->clips().front().id);
  }
  updateState();
}

void ClipsPanel::updateState() {
  const bool open = document_ != nullptr;
  const bool writable = open && document_->readOnlyReason().isEmpty();
  import_->setEnabled(writable);
  importEaf_->setEnabled(writable && clip_);
  exportEaf_->setEnabled(open && clip_);
  if (!open) {
    file_->setText(tr("No unit database: open one, or make a new one for the avatar."));
    return;
  }
  const QString name = QFileInfo(document_->fileName()).fileName();
  file_->setText(writable ? tr("%1 — %2 clips").arg(name).arg(document_->clips().size())
                          : tr("<b>%1 is read-only:</b> %2").arg(name, document_->readOnlyReason().toHtmlEscaped()));
}

void ClipsPanel::chooseClip(long long clip) {
  clip_ = clip;
  units_->setClip(clip);
  showChosenClip();
  updateState();
  emit clipChosen(clip);
}

// Selects the chosen clip's row (through the filter's sorting) without choosing it again.
void ClipsPanel::showChosenClip() {
  const int row = clips_->rowOf(clip_);
  if (row < 0) return;
  const QSignalBlocker quiet(clipView_->selectionModel());
  clipView_->selectRow(proxy_->mapFromSource(clips_->index(row, 0)).row());
}

QString ClipsPanel::message() const { return message_->text(); }

void ClipsPanel::selectUnit(long long unit) {
  const int row = units_->rowOf(unit);
  if (row < 0) return;
  const QSignalBlocker quiet(unitView_->selectionModel());
  unitView_->selectRow(row);
}

// Problems stay in view under the buttons until the next one, rather than in a dialog that
// interrupts a session of annotating.
void ClipsPanel::report(const QString& message) {
  message_->setText(message);
  message_->setVisible(!message.isEmpty());
  emit problem(message);
}

bool ClipsPanel::importFiles(const QStringList& files) {
  if (!document_ || files.isEmpty()) return false;
  if (!document_->readOnlyReason().isEmpty()) {
    report(document_->readOnlyReason());
    return false;
  }
  const io::ClipImporters importers = plugins::clipImporters();
  const BackgroundOutcome outcome = writeInBackground(
      this, document_->fileName(), tr("Importing clips…"), QStringLiteral("importProgress"), int(files.size()) * 3,
      [&](motiondb::Database& db, const BackgroundSteps& steps) -> Status {
        for (int i = 0; i < int(files.size()) && !steps.cancelled(); ++i) {
          steps.report(tr("Importing %1…").arg(QFileInfo(files[i]).fileName()), i * 3);
          AVATARA_TRY(clip, motiondb::clipFromFile(db, files[i].toStdString(), importers));
          AVATARA_CHECK(db.importClip(clip, [&](const std::string&, std::size_t done, std::size_t) {
            steps.report({}, i * 3 + int(done));
          }));
        }
        return success();
      });
  document_->reload();
  updateState();
  if (!outcome.error.empty()) {
    report(tr("Nothing was imported: %1").arg(QString::fromStdString(outcome.error)));
    return false;
  }
  if (outcome.cancelled) return false;
  if (!document_->clips().empty()) chooseClip(document_->clips().back().id);
  return true;
}

bool ClipsPanel::exportEaf(const QString& file) {
  if (!document_ || !clip_) return false;
  auto done = motiondb::exportEaf(document_->database(), clip_, file.toStdString());
  if (!done) report(QString::fromStdString(done.error().message));
  return done.ok();
}

bool ClipsPanel::importEaf(const QString& file) {
  if (!document_ || !clip_) return false;
  motiondb::EafSummary summary;
  auto next = motiondb::readEaf(document_->database(), file.toStdString(), clip_, &summary);
  if (!next) {
    report(QString::fromStdString(next.error().message));
    return false;
  }
  if (!document_->replace(tr("Import %1").arg(QFileInfo(file).fileName()), clip_, *next)) return false;  // refused: reported
  if (!summary.warnings.empty()) report(QString::fromStdString(summary.warnings.front()));
  return true;
}

}  // namespace avatara::editor
