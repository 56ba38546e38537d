#include "editor/panels/preview_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "editor/document/avatar_document.h"
#include "editor/preview/performance_preview.h"
#include "editor/preview/timeline_view.h"
#include "editor/viewport/viewport.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/player/performance_player.h"

namespace avatara::editor {

PreviewPanel::PreviewPanel(Viewport* viewport, QWidget* parent)
    : QWidget(parent),
      viewport_(viewport),
      preview_(new PerformancePreview(this)),
      timeline_(new TimelineView),
      text_(new QLineEdit),
      language_(new QComboBox),
      speak_(new QPushButton(tr("Speak"))),
      playPause_(new QPushButton(tr("Play"))),
      gestures_(new QPushButton(tr("Gestures: none"))),
      status_(new QLabel),
      clock_(new QTimer(this)) {
  text_->setObjectName(QStringLiteral("previewText"));
  text_->setPlaceholderText(tr("A sentence to perform, e.g. Hello, and welcome! Here is the form you need."));
  language_->setObjectName(QStringLiteral("previewLanguage"));
  language_->addItem(tr("English"), QStringLiteral("en"));
  language_->addItem(tr("Mandarin"), QStringLiteral("zh"));
  speak_->setObjectName(QStringLiteral("previewSpeak"));
  playPause_->setObjectName(QStringLiteral("previewPlay"));
  playPause_->setEnabled(false);
  timeline_->setObjectName(QStringLiteral("previewTimeline"));
  auto* row = new QHBoxLayout;
  row->addWidget(text_, 1);
  row->addWidget(language_);
  row->addWidget(speak_);
  row->addWidget(playPause_);
  row->addWidget(gestures_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(status_);
  layout->addWidget(timeline_, 1);

  clock_->setInterval(15);
  connect(clock_, &QTimer::timeout, this, &PreviewPanel::tick);
  connect(text_, &QLineEdit::returnPressed, this, &PreviewPanel::speak);
  connect(speak_, &QPushButton::clicked, this, &PreviewPanel::speak);
  connect(playPause_, &QPushButton::clicked, this, [this] { playing() ? pause() : play(); });
  gestures_->setObjectName(QStringLiteral("previewGestures"));
  gestures_->setToolTip(tr("The motion database the gestures are spliced from"));
  connect(gestures_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Gestures from a motion database"), QString(),
                                                      tr("Motion databases (*.db);;All files (*)"));
    if (!file.isEmpty()) setMotionDatabase(file);
  });
  connect(timeline_, &TimelineView::scrubbed, this, [this](double t) {
    pause();
    showAt(t);
  });
  connect(preview_, &PerformancePreview::finished, this, [this] {
    speak_->setEnabled(true);
    player::PerformancePlayer& player = *preview_->player();
    timeline_->setSchedule(preview_->schedule(), player.begin(), player.end());
    const auto& warnings = preview_->warnings();
    status_->setText(tr("%1 words, %2 s%3")
                         .arg(preview_->schedule()->words.size())
                         .arg(player.duration(), 0, 'f', 2)
                         .arg(warnings.empty() ? QString() : QStringLiteral(" — ") + QString::fromStdString(warnings.front())));
    playPause_->setEnabled(true);
    play();
  });
  connect(preview_, &PerformancePreview::failed, this, [this](const QString& message) {
    speak_->setEnabled(true);
    status_->setText(message);
  });
}

PreviewPanel::~PreviewPanel() = default;

void PreviewPanel::setDocument(AvatarDocument* document) {
  stop();
  preview_->reset();
  speak_->setEnabled(true);
  document_ = document;
  timeline_->setSchedule(nullptr, 0.0, 1.0);
  playPause_->setEnabled(false);
  status_->clear();
  if (document_) frame_ = model::restFrame(document_->avatar());
}

void PreviewPanel::setMotionDatabase(const QString& file) {
  preview_->setMotionDatabase(file.toStdString());
  gestures_->setText(file.isEmpty() ? tr("Gestures: none") : tr("Gestures: %1").arg(QFileInfo(file).fileName()));
}

void PreviewPanel::speak() {
  if (!document_ || text_->text().trimmed().isEmpty() || preview_->busy()) return;
  pause();
  pipeline::ScheduleRequest request;
  request.text = text_->text().trimmed().toStdString();
  request.language = language_->currentData().toString().toStdString();
  speak_->setEnabled(false);
  status_->setText(tr("Scheduling…"));
  preview_->start(document_->avatar(), document_->face(), request);
}

bool PreviewPanel::playing() const { return clock_->isActive(); }

void PreviewPanel::play() {
  player::PerformancePlayer* player = preview_->player();
  if (!player) return;
  playFrom_ = timeline_->time() >= player->end() - 1e-3 || timeline_->time() < player->begin() ? player->begin() : timeline_->time();
  elapsed_.start();
  clock_->start();
  playPause_->setText(tr("Pause"));
  showAt(playFrom_);
}

void PreviewPanel::pause() {
  clock_->stop();
  playPause_->setText(tr("Play"));
}

void PreviewPanel::seek(double t) {
  pause();
  showAt(t);
}

void PreviewPanel::stop() {
  pause();
  if (document_ && viewport_) viewport_->refreshPose();
}

void PreviewPanel::tick() {
  player::PerformancePlayer* player = preview_->player();
  if (!player) return pause();
  // The preview's own clock: wall time since Play, whatever the frames cost to draw.
  const double t = playFrom_ + double(elapsed_.nsecsElapsed()) * 1e-9;
  showAt(std::min(t, player->end()));
  if (t >= player->end()) pause();
}

void PreviewPanel::showAt(double t) {
  player::PerformancePlayer* player = preview_->player();
  if (!player || !document_) return;
  t = std::clamp(t, player->begin(), player->end());
  player->evaluate(t, frame_);
  timeline_->setTime(t);
  viewport_->showFrame(frame_);
}

}  // namespace avatara::editor
