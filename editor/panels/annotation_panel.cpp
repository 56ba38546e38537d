#include "editor/panels/annotation_panel.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QCompleter>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QKeyEvent>
#include <QTimer>
#include <QVBoxLayout>

#include "editor/annotation/annotation_timeline.h"
#include "editor/document/avatar_document.h"
#include "editor/document/motion_document.h"
#include "editor/viewport/viewport.h"
#include "runtime/io/clip_importer.h"
#include "runtime/player/clip_player.h"

namespace avatara::editor {

AnnotationPanel::AnnotationPanel(Viewport* viewport, QWidget* parent)
    : QWidget(parent),
      viewport_(viewport),
      timeline_(new AnnotationTimeline),
      playPause_(new QPushButton(tr("Play"))),
      loop_(new QCheckBox(tr("Loop"))),
      unitOnly_(new QCheckBox(tr("Unit only"))),
      position_(new QLabel),
      function_(new QComboBox),
      annotator_(new QLineEdit(qEnvironmentVariable("USER"))),
      comment_(new QLineEdit),
      clock_(new QTimer(this)) {
  timeline_->setObjectName(QStringLiteral("annotationTimeline"));
  playPause_->setObjectName(QStringLiteral("annotationPlay"));
  loop_->setObjectName(QStringLiteral("annotationLoop"));
  unitOnly_->setObjectName(QStringLiteral("annotationUnitOnly"));
  position_->setObjectName(QStringLiteral("annotationPosition"));
  position_->setMinimumWidth(position_->fontMetrics().horizontalAdvance(QStringLiteral("frame 0000 · 00.00 s")));
  // The function: a controlled vocabulary, searched as one types.
  function_->setObjectName(QStringLiteral("annotationFunction"));
  function_->setEditable(true);
  function_->setInsertPolicy(QComboBox::NoInsert);
  function_->setMinimumContentsLength(14);
  function_->completer()->setFilterMode(Qt::MatchContains);
  function_->completer()->setCompletionMode(QCompleter::PopupCompletion);
  function_->setToolTip(tr("The communicative function (the database's taxonomy); Enter annotates the selected unit"));
  annotator_->setObjectName(QStringLiteral("annotationAnnotator"));
  annotator_->setPlaceholderText(tr("annotator"));
  annotator_->setMaximumWidth(110);
  comment_->setObjectName(QStringLiteral("annotationComment"));
  comment_->setPlaceholderText(tr("comment"));
  auto* annotate = new QPushButton(tr("Annotate"));
  annotate->setObjectName(QStringLiteral("annotationAnnotate"));
  auto* split = new QPushButton(tr("Split (S)"));
  auto* merge = new QPushButton(tr("Merge (M)"));
  auto* remove = new QPushButton(tr("Remove"));
  remove->setToolTip(tr("Removes the selected unit's last annotation"));

  auto* row = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{playPause_, loop_, unitOnly_, position_}) row->addWidget(w);
  row->addSpacing(12);
  row->addWidget(function_);
  row->addWidget(annotator_);
  row->addWidget(comment_, 1);
  for (QWidget* w : std::initializer_list<QWidget*>{annotate, split, merge, remove}) row->addWidget(w);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(timeline_, 1);

  clock_->setInterval(15);
  connect(clock_, &QTimer::timeout, this, &AnnotationPanel::tick);
  connect(playPause_, &QPushButton::clicked, this, [this] { playing() ? pause() : play(); });
  connect(annotate, &QPushButton::clicked, this, [this] { annotateSelected(function_->currentText()); });
  // Enter annotates (taken before the line edit and the combo box each act on it; with the
  // completion list open, the first Enter picks the completion and the next annotates).
  function_->lineEdit()->installEventFilter(this);
  connect(split, &QPushButton::clicked, this, &AnnotationPanel::splitAtPlayhead);
  connect(merge, &QPushButton::clicked, this, &AnnotationPanel::mergeWithNext);
  connect(remove, &QPushButton::clicked, this, &AnnotationPanel::removeAnnotation);
  connect(timeline_, &AnnotationTimeline::scrubbed, this, [this](double frame) {
    pause();
    showAt(frame);
  });
  connect(timeline_, &AnnotationTimeline::unitClicked, this, [this](long long unit) {
    emit unitSelected(unit);
    updateLabel();
  });
  connect(timeline_, &AnnotationTimeline::syncPointMoved, this, &AnnotationPanel::moveSyncPoint);
  connect(timeline_, &AnnotationTimeline::syncPointAccepted, this, &AnnotationPanel::acceptSyncPoint);
  connect(timeline_, &AnnotationTimeline::edgeMoved, this, &AnnotationPanel::moveEdge);

  // The annotator's keys work while the timeline has the focus, ahead of the window's
  // one-letter tool shortcuts (S, M, K, L, B), as a text field's typing does.
  timeline_->installEventFilter(this);
  updateLabel();
}

AnnotationPanel::~AnnotationPanel() = default;

bool AnnotationPanel::handleKey(int key) {
  switch (key) {
    case Qt::Key_Space: playing() ? pause() : play(); return true;
    case Qt::Key_K: pause(); return true;
    case Qt::Key_L: play(speed_ >= 1.0 ? std::min(8.0, speed_ * 2.0) : 1.0); return true;
    case Qt::Key_J: play(speed_ <= -1.0 ? std::max(-8.0, speed_ * 2.0) : -1.0); return true;
    case Qt::Key_Right: seek(std::round(playhead()) + 1); return true;
    case Qt::Key_Left: seek(std::round(playhead()) - 1); return true;
    case Qt::Key_Home: seek(loopRange().first); return true;
    case Qt::Key_End: seek(loopRange().second); return true;
    case Qt::Key_S: splitAtPlayhead(); return true;
    case Qt::Key_B: markBoundary(); return true;
    case Qt::Key_M: mergeWithNext(); return true;
    case Qt::Key_Delete: removeAnnotation(); return true;
    case Qt::Key_A: acceptSyncPoint(selectedUnit(), {}); return true;
    default: return false;
  }
}

bool AnnotationPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == function_->lineEdit() && event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key == Qt::Key_Return || key == Qt::Key_Enter) {
      annotateSelected(function_->currentText());
      return true;
    }
  }
  if (watched == timeline_ && (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress)) {
    auto* key = static_cast<QKeyEvent*>(event);
    static const int kKeys[] = {Qt::Key_Space, Qt::Key_K, Qt::Key_L, Qt::Key_J, Qt::Key_Right, Qt::Key_Left,
                                Qt::Key_Home, Qt::Key_End, Qt::Key_S, Qt::Key_B, Qt::Key_M, Qt::Key_Delete, Qt::Key_A};
    const bool ours = (key->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier &&
                      std::find(std::begin(kKeys), std::end(kKeys), key->key()) != std::end(kKeys);
    if (ours) {
      event->accept();
      if (event->type() == QEvent::KeyPress) handleKey(key->key());
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

void AnnotationPanel::setDocument(MotionDocument* document) {
  pause();
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  clip_ = 0;
  function_->clear();
  if (document_) {
    for (const auto& f : document_->functions())
      function_->addItem(QString::fromStdString(f.name), QString::fromStdString(f.description));
    for (int i = 0; i < function_->count(); ++i) function_->setItemData(i, function_->itemData(i), Qt::ToolTipRole);
    function_->setCurrentIndex(-1);
    connect(document_, &MotionDocument::unitsChanged, this, [this](long long clip) {
      if (clip == clip_) refreshUnits();
    });
    connect(document_, &MotionDocument::clipsChanged, this, [this] {
      if (clip_ && !document_->clip(clip_)) setClip(0);
      else refreshUnits();
    });
  }
  refreshUnits();
}

void AnnotationPanel::setAvatarDocument(AvatarDocument* document) {
  pause();
  avatar_ = document;
  player_.reset();
  frame_ = {};
  rebuildPlayer();
}

void AnnotationPanel::setClip(long long clip) {
  pause();
  clip_ = clip;
  refreshUnits();
  rebuildPlayer();
  if (const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr; units && !units->units.empty())
    selectUnit(units->units.front().id);
  showAt(0);
}

void AnnotationPanel::refreshUnits() {
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  const motiondb::ClipRow* row = document_ ? document_->clip(clip_) : nullptr;
  timeline_->setUnits(units, row ? row->frames : 0);
  updateLabel();
}

void AnnotationPanel::rebuildPlayer() {
  player_.reset();
  if (!avatar_ || !document_ || !clip_ || !avatar_->avatar().rig()) return;
  const motiondb::Database& db = document_->database();
  auto motion = db.clipMotion(clip_);
  if (!motion) return;
  // The database's clips are on its skeleton; the avatar's joint maps carry them onto its biped.
  auto player = player::ClipPlayer::create(avatar_->avatar(), io::ImportedClip{db.skeleton(), std::move(*motion)},
                                           document_->clip(clip_)->name);
  if (!player) {
    position_->setToolTip(QString::fromStdString(player.error().message));
    return;
  }
  player_ = std::make_unique<player::ClipPlayer>(std::move(*player));
  frame_ = model::restFrame(avatar_->avatar());
}

void AnnotationPanel::selectUnit(long long unit) {
  timeline_->selectUnit(unit);
  // The chosen unit's function, ready to be changed.
  if (const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr) {
    for (const auto& u : units->units) {
      if (u.id != unit) continue;
      if (!u.annotations.empty()) function_->setCurrentText(QString::fromStdString(u.annotations.front().function));
      if (!timeline_->underMouse()) {
        const double inside = std::clamp(playhead(), double(u.first), double(u.last));
        if (inside != playhead()) showAt(double(u.first));
      }
    }
  }
  updateLabel();
}

long long AnnotationPanel::selectedUnit() const { return timeline_->selectedUnit(); }

bool AnnotationPanel::playing() const { return clock_->isActive(); }

double AnnotationPanel::playhead() const { return timeline_->playhead(); }

void AnnotationPanel::setLoop(bool on) { loop_->setChecked(on); }

std::pair<double, double> AnnotationPanel::loopRange() const {
  const motiondb::ClipRow* row = document_ ? document_->clip(clip_) : nullptr;
  std::pair<double, double> range{0.0, row ? double(row->frames - 1) : 0.0};
  if (unitOnly_->isChecked() && document_ && document_->units(clip_)) {
    for (const auto& u : document_->units(clip_)->units)
      if (u.id == selectedUnit()) range = {double(u.first), double(u.last)};
  }
  return range;
}

void AnnotationPanel::play(double speed) {
  if (!document_ || !clip_) return;
  speed_ = speed;
  playFrom_ = playhead();
  const auto [first, last] = loopRange();
  // Playing forward from the end (or back from the start) starts over.
  if (speed_ > 0 && playFrom_ >= last) playFrom_ = first;
  if (speed_ < 0 && playFrom_ <= first) playFrom_ = last;
  elapsed_.start();
  clock_->start();
  playPause_->setText(tr("Pause"));
}

void AnnotationPanel::pause() {
  clock_->stop();
  speed_ = 0.0;
  playPause_->setText(tr("Play"));
}

void AnnotationPanel::seek(double frame) {
  pause();
  showAt(frame);
}

void AnnotationPanel::tick() {
  if (!document_) return pause();
  // Its own clock: wall time since Play at the shuttle's speed, whatever frames cost to draw.
  const double fps = document_->database().framesPerSecond();
  double frame = playFrom_ + double(elapsed_.nsecsElapsed()) * 1e-9 * fps * speed_;
  const auto [first, last] = loopRange();
  if (frame > last || frame < first) {
    if (!loop_->isChecked()) {
      showAt(std::clamp(frame, first, last));
      return pause();
    }
    const double span = std::max(1.0, last - first);
    frame = first + std::fmod(std::fmod(frame - first, span) + span, span);
    playFrom_ = frame;
    elapsed_.restart();
  }
  showAt(frame);
}

void AnnotationPanel::showAt(double frame) {
  timeline_->setPlayhead(frame);
  updateLabel();
  if (!player_ || !viewport_ || !document_) return;
  player_->evaluate(timeline_->playhead() / document_->database().framesPerSecond(), frame_);
  viewport_->showFrame(frame_);
}

void AnnotationPanel::updateLabel() {
  const double fps = document_ ? document_->database().framesPerSecond() : 30.0;
  position_->setText(clip_ ? tr("frame %1 · %2 s").arg(std::lround(playhead())).arg(playhead() / fps, 0, 'f', 2) : QString());
}

long long AnnotationPanel::unitAtPlayhead() const {
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  if (!units) return 0;
  long long found = 0;
  for (const auto& u : units->units)
    if (playhead() >= double(u.first) && playhead() <= double(u.last)) found = u.id;
  return found;
}

bool AnnotationPanel::splitAtPlayhead() {
  const long long unit = unitAtPlayhead();
  if (!document_ || !unit) return false;
  const std::size_t frame = std::size_t(std::lround(playhead()));
  motiondb::Database& db = document_->database();
  long long created = 0;
  const bool done = document_->edit(tr("Split unit %1 at frame %2").arg(unit).arg(frame), clip_, [&]() -> Status {
    AVATARA_TRY(id, db.split(unit, frame));
    created = id;
    return success();
  });
  if (done) {
    selectUnit(created);
    emit unitSelected(created);
  }
  return done;
}

bool AnnotationPanel::markBoundary() {
  if (!document_) return false;
  const double back = kReactionDelay * document_->database().framesPerSecond() * (playing() ? std::abs(speed_) : 0.0);
  timeline_->setPlayhead(playhead() - back);
  return splitAtPlayhead();
}

bool AnnotationPanel::mergeWithNext() {
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  if (!units) return false;
  const long long unit = selectedUnit() ? selectedUnit() : unitAtPlayhead();
  for (std::size_t i = 0; i + 1 < units->units.size(); ++i) {
    if (units->units[i].id != unit) continue;
    const long long next = units->units[i + 1].id;
    motiondb::Database& db = document_->database();
    return document_->edit(tr("Merge units %1 and %2").arg(unit).arg(next), clip_, [&] { return db.merge(unit, next); });
  }
  return false;
}

bool AnnotationPanel::annotateSelected(const QString& function) {
  const long long unit = selectedUnit();
  if (!document_ || !unit) return false;
  const QString name = function.trimmed();
  if (!document_->isFunction(name)) {
    emit document_->refused(tr("'%1' is not a function of the database's taxonomy; choose one from the list").arg(name));
    return false;
  }
  motiondb::Database& db = document_->database();
  return document_->edit(tr("Annotate unit %1 as %2").arg(unit).arg(name), clip_, [&]() -> Status {
    AVATARA_CHECK(db.annotate(unit, name.toStdString(), 1.0f, annotator_->text().trimmed().toStdString(),
                              comment_->text().trimmed().toStdString()));
    return success();
  });
}

bool AnnotationPanel::removeAnnotation() {
  const long long unit = selectedUnit();
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  if (!units || !unit) return false;
  motiondb::ClipUnits next = *units;
  for (auto& u : next.units) {
    if (u.id != unit || u.annotations.empty()) continue;
    const std::string function = u.annotations.back().function;
    u.annotations.pop_back();
    if (u.annotations.empty()) u.kind = "segment";
    return document_->replace(tr("Remove %1 from unit %2").arg(QString::fromStdString(function)).arg(unit), clip_, next);
  }
  return false;
}

bool AnnotationPanel::moveSyncPoint(long long unit, const QString& name, double frame) {
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  if (!units) return false;
  motiondb::ClipUnits next = *units;
  for (auto& u : next.units)
    if (u.id == unit) {
      u.phases[name.toStdString()] = float(frame);
      u.estimated.erase(name.toStdString());  // moved by hand: the annotator's now
    }
  return document_->replace(tr("Move %1 of unit %2").arg(name).arg(unit), clip_, next);
}

bool AnnotationPanel::acceptSyncPoint(long long unit, const QString& name) {
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  if (!units) return false;
  motiondb::ClipUnits next = *units;
  for (auto& u : next.units) {
    if (u.id != unit || u.estimated.empty()) continue;
    if (name.isEmpty()) u.estimated.clear();
    else if (!u.estimated.erase(name.toStdString())) return false;
    return document_->replace(name.isEmpty() ? tr("Accept the estimated sync points of unit %1").arg(unit)
                                             : tr("Accept %1 of unit %2").arg(name).arg(unit),
                              clip_, next);
  }
  return false;
}

bool AnnotationPanel::moveEdge(long long unit, bool atEnd, std::size_t frame) {
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  if (!units) return false;
  const auto& all = units->units;
  const auto it = std::find_if(all.begin(), all.end(), [&](const motiondb::UnitRow& u) { return u.id == unit; });
  if (it == all.end()) return false;
  // A boundary two units share moves for both: two trims in one edit (each drops the sync
  // points left outside its unit).
  const motiondb::UnitRow* neighbour = nullptr;
  if (atEnd && it + 1 != all.end() && (it + 1)->first == it->last) neighbour = &*(it + 1);
  if (!atEnd && it != all.begin() && (it - 1)->last == it->first) neighbour = &*(it - 1);
  const motiondb::UnitRow moved = *it;
  motiondb::Database& db = document_->database();
  return document_->edit(tr("Trim unit %1").arg(unit), clip_, [&]() -> Status {
    if (neighbour)
      AVATARA_CHECK(atEnd ? db.trim(neighbour->id, frame, neighbour->last) : db.trim(neighbour->id, neighbour->first, frame));
    return atEnd ? db.trim(moved.id, moved.first, frame) : db.trim(moved.id, frame, moved.last);
  });
}

}  // namespace avatara::editor
