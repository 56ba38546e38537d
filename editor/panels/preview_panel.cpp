#include "editor/panels/preview_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressDialog>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "editor/document/avatar_document.h"
#include "editor/preview/performance_preview.h"
#include "editor/preview/speech_sound.h"
#include "editor/preview/timeline_view.h"
#include "editor/viewport/viewport.h"
#include "plugins/ffmpeg/ffmpeg_video.h"
#include "plugins/pocketsphinx/recording_reader.h"
#include "runtime/core/xml_text.h"
#include "render/camera.h"
#include "render/frame_recorder.h"
#include "render/frame_sink.h"
#include "render/offscreen_renderer.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/player/performance_player.h"

namespace avatara::editor {

PreviewPanel::PreviewPanel(Viewport* viewport, QWidget* parent)
    : QWidget(parent),
      viewport_(viewport),
      preview_(new PerformancePreview(this)),
      sound_(new SpeechSound(this)),
      timeline_(new TimelineView),
      text_(new QLineEdit),
      language_(new QComboBox),
      speak_(new QPushButton(tr("Speak"))),
      script_(new QPushButton(tr("Script…"))),
      recording_(new QPushButton(tr("Recording…"))),
      playPause_(new QPushButton(tr("Play"))),
      gestures_(new QPushButton(tr("Gestures: none"))),
      render_(new QPushButton(tr("Render…"))),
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
  row->addWidget(script_);
  row->addWidget(recording_);
  row->addWidget(playPause_);
  row->addWidget(gestures_);
  row->addWidget(render_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(status_);
  layout->addWidget(timeline_, 1);

  clock_->setInterval(15);
  connect(clock_, &QTimer::timeout, this, &PreviewPanel::tick);
  connect(text_, &QLineEdit::returnPressed, this, &PreviewPanel::speak);
  connect(speak_, &QPushButton::clicked, this, &PreviewPanel::speak);
  render_->setObjectName(QStringLiteral("previewRender"));
  render_->setEnabled(false);
  render_->setToolTip(tr("Render the performance to an mp4 with its sound, as avatara say does"));
  connect(render_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Render the performance"), QString(), tr("Video (*.mp4)"));
    if (file.isEmpty()) return;
    if (Status done = renderVideo(file.endsWith(QLatin1String(".mp4")) ? file : file + QStringLiteral(".mp4")); !done)
      status_->setText(QString::fromStdString(done.error().message));
  });
  script_->setObjectName(QStringLiteral("previewScript"));
  script_->setToolTip(tr("Perform a script: XML-tagged text or BML, English or Mandarin"));
  connect(script_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Perform a script"), QString(),
                                                      tr("Scripts (*.xml *.bml);;All files (*)"));
    if (!file.isEmpty()) speakScript(file);
  });
  recording_->setObjectName(QStringLiteral("previewRecording"));
  recording_->setToolTip(tr("Perform a recording of the typed sentence (English), lip-synced from it"));
  connect(recording_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Perform a recording of the typed sentence"), QString(),
                                                      tr("Sound (*.wav *.flac *.mp3 *.ogg *.opus *.m4a);;All files (*)"));
    if (!file.isEmpty()) speakRecording(file);
  });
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
    timeline_->setSound(preview_->audio(), preview_->schedule()->audioOffset);
    timeline_->setLife(&player.life());
    const player::BodyLanguage* body = player.bodyLanguage();
    timeline_->setLandedStrokes(body ? &body->splice.units : nullptr, body ? body->lead : 0.0);
    sound_->setSpeech(preview_->audio());
    const auto& warnings = preview_->warnings();
    QString text = tr("%1 words, %2 s").arg(preview_->schedule()->words.size()).arg(player.duration(), 0, 'f', 2);
    if (body) text += tr(", %n gesture(s) spliced", nullptr, int(body->splice.units.size()));
    if (const int missed = timeline_->missedStrokes()) text += tr(", %n stroke(s) off their word", nullptr, missed);
    if (!sound_->silence().isEmpty()) text += QStringLiteral(" (") + sound_->silence() + QStringLiteral(")");
    if (!warnings.empty()) text += QStringLiteral(" — ") + QString::fromStdString(warnings.front());
    status_->setText(text);
    playPause_->setEnabled(true);
    render_->setEnabled(true);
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
  sound_->setSpeech(nullptr);
  timeline_->setSound(nullptr, 0.0);
  timeline_->setLandedStrokes(nullptr, 0.0);
  preview_->reset();
  speak_->setEnabled(true);
  document_ = document;
  timeline_->setSchedule(nullptr, 0.0, 1.0);
  timeline_->setLife(nullptr);
  playPause_->setEnabled(false);
  render_->setEnabled(false);
  status_->clear();
  if (document_) {
    frame_ = model::restFrame(document_->avatar());
    std::vector<std::string> names(21);
    for (int id = 1; id <= 20; ++id)
      if (const face::Viseme* v = document_->findViseme(id)) names[std::size_t(id)] = v->name;
    timeline_->setVisemeNames(std::move(names));
  }
}

void PreviewPanel::setMotionDatabase(const QString& file) {
  preview_->setMotionDatabase(file.toStdString());
  gestures_->setText(file.isEmpty() ? tr("Gestures: none") : tr("Gestures: %1").arg(QFileInfo(file).fileName()));
}

void PreviewPanel::speak() {
  if (!document_ || text_->text().trimmed().isEmpty()) return;
  pipeline::ScheduleRequest request;
  request.text = text_->text().trimmed().toStdString();
  request.language = language_->currentData().toString().toStdString();
  schedule(request);
}

void PreviewPanel::speakScript(const QString& file) {
  if (!document_) return;
  pipeline::ScheduleRequest request;
  request.script = file.toStdString();
  request.language = language_->currentData().toString().toStdString();
  schedule(request);
}

bool PreviewPanel::speakRecording(const QString& file) {
  if (!document_) return false;
  const QString transcript = text_->text().trimmed();
  if (transcript.isEmpty()) {
    status_->setText(tr("Type what the recording says, then choose it: the lips are aligned with those words."));
    return false;
  }
  // Through the pipeline as BML's prerecorded speech, so the rules, life and gestures treat it
  // as any sentence.
  const QString bml = scratch_.filePath(QStringLiteral("recording.bml"));
  QFile out(bml);
  if (!scratch_.isValid() || !out.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
    status_->setText(tr("Cannot write the preview's BML in %1").arg(scratch_.path()));
    return false;
  }
  const std::string language = language_->currentData().toString().toStdString();
  out.write(("<bml id=\"recording\" xml:lang=\"" + language + "\"><speech id=\"s1\"><text>" + xml_text::escape(transcript.toStdString()) +
             "</text><description type=\"audio\"><audiofile ref=\"" + xml_text::escape(QFileInfo(file).absoluteFilePath().toStdString()) +
             "\"/></description></speech></bml>\n").c_str());
  out.close();
  pipeline::ScheduleRequest request;
  request.script = bml.toStdString();
  request.language = language;
  const model::Avatar& avatar = document_->avatar();
  request.recordings = plugins::makeRecordingReader(
      {avatar.recognizerPhonemeMap("en"), {{"en", avatar.visemeClassifier("en")}, {"zh", avatar.visemeClassifier("zh")}}, avatar.description.string()});
  schedule(request);
  return true;
}

void PreviewPanel::schedule(const pipeline::ScheduleRequest& request) {
  if (preview_->busy()) return;
  pause();
  speak_->setEnabled(false);
  status_->setText(request.script ? tr("Scheduling %1…").arg(QFileInfo(QString::fromStdString(request.script->string())).fileName())
                                  : tr("Scheduling…"));
  preview_->start(document_->avatar(), document_->face(), request);
}

bool PreviewPanel::playing() const { return clock_->isActive(); }

void PreviewPanel::play() {
  player::PerformancePlayer* player = preview_->player();
  if (!player) return;
  playFrom_ = timeline_->time() >= player->end() - 1e-3 || timeline_->time() < player->begin() ? player->begin() : timeline_->time();
  elapsed_.start();
  clock_->start();
  sound_->play(playFrom_ - preview_->schedule()->audioOffset);
  playPause_->setText(tr("Pause"));
  showAt(playFrom_);
}

void PreviewPanel::pause() {
  clock_->stop();
  sound_->stop();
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

Status PreviewPanel::renderVideo(const QString& file, int width, int height) {
  player::PerformancePlayer* player = preview_->player();
  if (!player || !document_) return Error{"nothing to render: speak a sentence first"};
  pause();
  const double fps = 30.0;
  const render::Timeline timeline{player->begin(), fps, player->frameCount(fps)};
  AVATARA_TRY(renderer, render::OffscreenRenderer::create({width, height, 4}));
  AVATARA_CHECK(renderer->load(document_->avatar()));
  const speech::Speech* audio = preview_->audio();
  // As `avatara say`: the video starts `lead` seconds before the speech.
  AVATARA_TRY(video, plugins::openVideo(file.toStdString(), {fps, audio, player->lead(), double(timeline.frames) / fps}));
  const render::CameraPreset preset = player->bodyLanguage() ? render::CameraPreset::Body : render::CameraPreset::Bust;
  const render::Camera camera = render::frameAvatar(document_->avatar(), preset, float(width) / float(height));
  QProgressDialog progress(tr("Rendering %1…").arg(QFileInfo(file).fileName()), tr("Cancel"), 0, int(timeline.frames), this);
  progress.setObjectName(QStringLiteral("renderProgress"));
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(500);
  model::AvatarFrame frame = model::restFrame(document_->avatar());
  const Status recorded = render::recordFrames(
      *renderer, camera, render::videoDrawOptions(), timeline, [&](double t, model::AvatarFrame& f) { player->evaluate(t, f); }, frame, *video,
      [&](std::size_t done, std::size_t) { progress.setValue(int(done)); }, [&] { return progress.wasCanceled(); });
  progress.reset();
  if (!recorded) return errorAt(file.toStdString(), recorded.error().message);
  status_->setText(tr("Rendered %1 (%2 frames)").arg(QFileInfo(file).fileName()).arg(timeline.frames));
  return success();
}

}  // namespace avatara::editor
