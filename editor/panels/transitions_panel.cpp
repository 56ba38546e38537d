#include "editor/panels/transitions_panel.h"

#include <cmath>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "editor/document/avatar_document.h"
#include "editor/document/background_write.h"
#include "editor/document/motion_document.h"
#include "editor/viewport/viewport.h"
#include "runtime/io/clip_importer.h"
#include "runtime/player/clip_player.h"

namespace avatara::editor {

namespace {

constexpr std::size_t kContext = 30;  // frames of source and target around a previewed blend

enum Column { Direction, Other, Frames, Cost, Blend, ColumnCount };

}  // namespace

TransitionsPanel::TransitionsPanel(Viewport* viewport, QWidget* parent)
    : QWidget(parent),
      viewport_(viewport),
      summary_(new QLabel),
      table_(new QTableWidget(0, ColumnCount)),
      previewButton_(new QPushButton(tr("Preview"))),
      rebuild_(new QPushButton(tr("Rebuild Graph…"))),
      clock_(new QTimer(this)) {
  table_->setObjectName(QStringLiteral("transitionTable"));
  table_->setHorizontalHeaderLabels({tr("Edge"), tr("Other clip"), tr("Frames"), tr("Cost (m)"), tr("Blend")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  summary_->setObjectName(QStringLiteral("transitionSummary"));
  previewButton_->setObjectName(QStringLiteral("transitionPreview"));
  rebuild_->setObjectName(QStringLiteral("transitionRebuild"));
  auto* stopButton = new QPushButton(tr("Stop"));
  auto* row = new QHBoxLayout;
  row->addWidget(summary_, 1);
  row->addWidget(previewButton_);
  row->addWidget(stopButton);
  row->addWidget(rebuild_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(table_, 1);
  clock_->setInterval(15);
  connect(clock_, &QTimer::timeout, this, &TransitionsPanel::tick);
  connect(previewButton_, &QPushButton::clicked, this, [this] { preview(table_->currentRow()); });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int r, int) { preview(r); });
  connect(stopButton, &QPushButton::clicked, this, &TransitionsPanel::stop);
  connect(rebuild_, &QPushButton::clicked, this, &TransitionsPanel::rebuildGraph);
  refresh();
}

TransitionsPanel::~TransitionsPanel() = default;

void TransitionsPanel::setDocument(MotionDocument* document) {
  stop();
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  clip_ = unit_ = 0;
  if (document_) connect(document_, &MotionDocument::changedOutside, this, &TransitionsPanel::refresh);
  refresh();
}

void TransitionsPanel::setAvatarDocument(AvatarDocument* document) {
  stop();
  avatar_ = document;
}

void TransitionsPanel::setUnit(long long clip, long long unit) {
  clip_ = clip;
  unit_ = unit;
  refresh();
}

void TransitionsPanel::refresh() {
  rows_.clear();
  table_->setRowCount(0);
  rebuild_->setEnabled(document_ && document_->readOnlyReason().isEmpty());
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  const motiondb::UnitRow* unit = nullptr;
  if (units)
    for (const auto& u : units->units)
      if (u.id == unit_) unit = &u;
  previewButton_->setEnabled(false);
  if (!unit) {
    summary_->setText(document_ ? tr("Choose a unit on the annotation timeline") : tr("No unit database"));
    return;
  }
  auto found = document_->database().transitionsTouching(clip_, unit->first, unit->last);
  if (!found) {
    summary_->setText(QString::fromStdString(found.error().message));
    return;
  }
  rows_ = std::move(*found);
  std::size_t out = 0;
  for (const auto& t : rows_) out += t.fromClip == clip_ && t.fromFrame >= unit->first && t.fromFrame <= unit->last;
  summary_->setText(rows_.empty() ? tr("Unit %1 has no transitions (build the graph?)").arg(unit_)
                                  : tr("Unit %1: %2 out, %3 in").arg(unit_).arg(out).arg(rows_.size() - out));
  table_->setRowCount(int(rows_.size()));
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const auto& t = rows_[i];
    const bool leaving = t.fromClip == clip_ && t.fromFrame >= unit->first && t.fromFrame <= unit->last;
    const auto set = [&](int column, const QString& text) { table_->setItem(int(i), column, new QTableWidgetItem(text)); };
    set(Direction, leaving ? tr("out →") : tr("← in"));
    set(Other, QString::fromStdString(leaving ? t.toName : t.fromName));
    set(Frames, QStringLiteral("%1 → %2").arg(t.fromFrame).arg(t.toFrame));
    set(Cost, QString::number(double(t.cost), 'f', 4));
    set(Blend, QString::number(t.blend));
  }
  table_->resizeColumnsToContents();
  previewButton_->setEnabled(!rows_.empty());
  if (!rows_.empty()) table_->selectRow(0);
}

bool TransitionsPanel::preview(int index) {
  stop();
  if (!document_ || !avatar_ || index < 0 || index >= int(rows_.size())) return false;
  const motiondb::Database& db = document_->database();
  auto motion = db.transitionMotion(rows_[std::size_t(index)], kContext, kContext);
  if (!motion) {
    summary_->setText(QString::fromStdString(motion.error().message));
    return false;
  }
  motion_ = std::make_unique<body::Clip>(*motion);
  auto player = player::ClipPlayer::create(avatar_->avatar(), io::ImportedClip{db.skeleton(), std::move(*motion)}, motion_->name);
  if (!player) {
    summary_->setText(QString::fromStdString(player.error().message));
    return false;
  }
  player_ = std::make_unique<player::ClipPlayer>(std::move(*player));
  frame_ = model::restFrame(avatar_->avatar());
  elapsed_.start();
  clock_->start();
  tick();
  return true;
}

void TransitionsPanel::stop() {
  clock_->stop();
  player_.reset();
}

bool TransitionsPanel::previewing() const { return clock_->isActive(); }

void TransitionsPanel::tick() {
  if (!player_ || !viewport_) return stop();
  const double length = std::max(1e-3, player_->duration());
  player_->evaluate(std::fmod(double(elapsed_.nsecsElapsed()) * 1e-9, length), frame_);
  viewport_->showFrame(frame_);
}

bool TransitionsPanel::rebuildGraph() {
  if (!document_ || !document_->readOnlyReason().isEmpty()) return false;
  stop();
  // The old graph stays until the new one commits.
  const BackgroundOutcome outcome = writeInBackground(
      this, document_->fileName(), tr("Building the transition graph…"), QStringLiteral("graphProgress"), 100,
      [](motiondb::Database& db, const BackgroundSteps& steps) -> Status {
        AVATARA_CHECK(db.buildGraph({}, [&](const std::string& stage, std::size_t done, std::size_t total) {
          steps.report(QString::fromStdString(stage), total ? int(100 * done / total) : 0);
        }));
        return success();
      });
  document_->checkForOutsideChanges();
  refresh();
  if (!outcome.error.empty()) summary_->setText(QString::fromStdString(outcome.error));
  return outcome.committed();
}

}  // namespace avatara::editor
