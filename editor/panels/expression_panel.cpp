#include "editor/panels/expression_panel.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QDialog>
#include <QFileDialog>
#include <QFormLayout>
#include <QImage>
#include <QInputDialog>
#include <QLineEdit>
#include <QRegularExpression>
#include <QUndoStack>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QVBoxLayout>

#include "editor/commands/edit_expression_command.h"
#include "editor/commands/edit_viseme_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "render/camera.h"
#include "render/face_sheet.h"
#include "render/offscreen_renderer.h"
#include "runtime/core/angles.h"
#include "runtime/face/face_rig.h"

namespace avatara::editor {

ExpressionPanel::ExpressionPanel(EditorState* state, QWidget* parent)
    : QWidget(parent),
      state_(state),
      shown_(new QComboBox),
      intensity_(new QSlider(Qt::Horizontal)),
      units_(new QVBoxLayout),
      channelsTitle_(new QLabel),
      channels_(new QVBoxLayout) {
  shown_->setObjectName(QStringLiteral("shownExpression"));
  intensity_->setObjectName(QStringLiteral("expressionIntensity"));
  intensity_->setRange(0, 100);
  intensity_->setValue(100);
  auto* sheetExpressions = new QPushButton(tr("Expression sheet…"));
  auto* sheetVisemes = new QPushButton(tr("Viseme sheet…"));
  auto* neutral = new QPushButton(tr("Neutral"));
  auto* add = new QPushButton(tr("New expression…"));
  add->setObjectName(QStringLiteral("newExpression"));
  auto* remove = new QPushButton(tr("Delete expression"));
  remove->setObjectName(QStringLiteral("deleteExpression"));
  auto* form = new QFormLayout;
  form->addRow(tr("Show"), shown_);
  form->addRow(tr("Intensity"), intensity_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(neutral);
  buttons->addWidget(sheetExpressions);
  buttons->addWidget(sheetVisemes);
  auto* edits = new QHBoxLayout;
  edits->addWidget(add);
  edits->addWidget(remove);
  auto* unitsBox = new QWidget;
  auto* both = new QVBoxLayout(unitsBox);
  both->addLayout(units_);
  both->addWidget(channelsTitle_);
  both->addLayout(channels_);
  both->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidget(unitsBox);
  scroll->setWidgetResizable(true);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addLayout(edits);
  layout->addWidget(new QLabel(tr("<b>Action units</b> (with an expression shown: its own)")));
  layout->addWidget(scroll, 1);
  connect(shown_, &QComboBox::currentIndexChanged, this, &ExpressionPanel::applyShown);
  connect(intensity_, &QSlider::valueChanged, this, &ExpressionPanel::applyShown);
  connect(neutral, &QPushButton::clicked, this, [this] {
    shown_->setCurrentIndex(0);
    updating_ = true;
    for (auto& [id, s] : unitSliders_) s->setValue(0);
    for (QSlider* s : channelSliders_) s->setValue(0);
    updating_ = false;
    state_->clearPreview();
  });
  connect(add, &QPushButton::clicked, this, &ExpressionPanel::addExpression);
  connect(remove, &QPushButton::clicked, this, &ExpressionPanel::deleteExpression);
  connect(sheetExpressions, &QPushButton::clicked, this, [this] { contactSheet(false); });
  connect(sheetVisemes, &QPushButton::clicked, this, [this] { contactSheet(true); });
}

void ExpressionPanel::setDocument(AvatarDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) {
    // An edit of an expression refreshes the list and the sliders' values; the sliders stay
    // (one of them may be the one being dragged).
    connect(document_, &AvatarDocument::expressionChanged, this, [this] {
      reloadList();
      showUnits();
    });
    connect(document_, &AvatarDocument::visemeChanged, this, &ExpressionPanel::showUnits);
    connect(document_, &AvatarDocument::faceRebound, this, [this] {
      reloadChannels();
      showUnits();
    });
  }
  reloadList();
  reloadUnits();
  reloadChannels();
}

void ExpressionPanel::reloadList() {
  QStringList keys, labels;
  if (document_) {
    const face::FaceKnowledge& knowledge = document_->face().knowledge;
    for (const face::Expression& e : knowledge.expressions) {
      keys << QStringLiteral("expression:") + QString::fromStdString(e.name);
      labels << QString::fromStdString(e.name);
    }
    for (const face::Viseme& v : knowledge.visemes) {
      keys << QStringLiteral("viseme:%1").arg(v.id);
      labels << tr("viseme %1 (%2 / %3)").arg(v.id).arg(QString::fromStdString(v.english), QString::fromStdString(v.mandarin));
    }
  }
  QStringList shownKeys;
  for (int i = 1; i < shown_->count(); ++i) shownKeys << shown_->itemData(i).toString();
  if (shownKeys == keys && shown_->count() > 0) return;
  const QString current = shown_->currentData().toString();
  const QSignalBlocker block(shown_);
  shown_->clear();
  shown_->addItem(tr("(none)"), QString());
  for (int i = 0; i < keys.size(); ++i) shown_->addItem(labels[i], keys[i]);
  const int index = shown_->findData(current);
  shown_->setCurrentIndex(index < 0 ? 0 : index);
}

namespace {

// What a channel slider spans: a rotator's angle limits (radians), a muscle's contraction 0..1.
std::pair<float, float> channelRange(const face::FaceRig& rig, std::size_t channel) {
  const face::Rotator* rotator = rig.rotator(channel);
  return rotator ? std::pair{rotator->minAngle, rotator->maxAngle} : std::pair{0.0f, 1.0f};
}

void addRow(QVBoxLayout* into, const QString& text, QSlider* slider) {
  auto* widget = new QWidget;
  auto* line = new QHBoxLayout(widget);
  line->setContentsMargins(0, 0, 0, 0);
  auto* label = new QLabel(text);
  label->setMinimumWidth(150);
  line->addWidget(label);
  line->addWidget(slider, 1);
  into->addWidget(widget);
}

}  // namespace

void ExpressionPanel::reloadUnits() {
  for (auto& [id, s] : unitSliders_) delete s->parentWidget();
  unitSliders_.clear();
  if (!document_) return;
  for (const face::ActionUnit& au : document_->face().knowledge.actionUnits) {
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setObjectName(QStringLiteral("au%1").arg(au.id));
    slider->setRange(0, 100);
    addRow(units_, QStringLiteral("AU%1 %2").arg(au.id).arg(QString::fromStdString(au.name)), slider);
    unitSliders_.emplace_back(au.id, slider);
    const int id = au.id;
    connect(slider, &QSlider::sliderPressed, this, [this] { ++gesture_; });
    connect(slider, &QSlider::valueChanged, this, [this, id](int value) { unitMoved(id, value); });
  }
}

void ExpressionPanel::reloadChannels() {
  std::vector<std::string> names;
  if (document_)
    for (std::size_t c = 0; c < document_->face().rig.channelCount(); ++c) names.push_back(document_->face().rig.channelName(c));
  if (names == channelNames_) return;
  channelNames_ = names;
  for (QSlider* s : channelSliders_) delete s->parentWidget();
  channelSliders_.clear();
  if (!document_) return;
  const face::FaceRig& rig = document_->face().rig;
  for (std::size_t c = 0; c < rig.channelCount(); ++c) {
    auto* slider = new QSlider(Qt::Horizontal);
    const std::string name = rig.channelName(c);
    slider->setObjectName(QStringLiteral("channel_") + QString::fromStdString(name));
    slider->setRange(0, 100);
    addRow(channels_, QString::fromStdString(name), slider);
    channelSliders_.push_back(slider);
    const auto [lo, hi] = channelRange(rig, c);
    connect(slider, &QSlider::sliderPressed, this, [this] { ++gesture_; });
    connect(slider, &QSlider::valueChanged, this, [this, name, lo, hi](int value) {
      if (updating_) return;
      const float v = lo + (hi - lo) * float(value) / 100.0f;
      if (editedViseme() > 0) channelMoved(name, v);
      else state_->setContraction(name, v);
    });
  }
}

int ExpressionPanel::editedViseme() const {
  const QString key = shown_->currentData().toString();
  return key.startsWith(QLatin1String("viseme:")) ? key.mid(7).toInt() : 0;
}

std::string ExpressionPanel::editedExpression() const {
  const QString key = shown_->currentData().toString();
  return key.startsWith(QLatin1String("expression:")) ? key.mid(11).toStdString() : std::string();
}

void ExpressionPanel::applyShown() {
  const QString key = shown_->currentData().toString();
  const float intensity = float(intensity_->value()) / 100.0f;
  state_->showExpression(editedExpression(), intensity);
  state_->showViseme(editedViseme(), intensity);
  showUnits();
}

// With an expression shown, the sliders are its action units; with a viseme, its action units
// and channels; otherwise the free pose's.
void ExpressionPanel::showUnits() {
  if (!document_) return;
  updating_ = true;
  const face::Expression* e = document_->findExpression(editedExpression());
  const face::Viseme* v = editedViseme() > 0 ? document_->findViseme(editedViseme()) : nullptr;
  const face::ActionUnitWeights* own = e ? &e->actionUnits : v ? &v->actionUnits : nullptr;
  for (auto& [id, slider] : unitSliders_) {
    float value = state_->actionUnit(id);
    if (own) {
      const auto it = own->find(id);
      value = it == own->end() ? 0.0f : it->second;
    }
    slider->setValue(int(std::lround(value * 100.0f)));
  }
  const face::FaceRig& rig = document_->face().rig;
  for (std::size_t c = 0; c < channelSliders_.size() && c < rig.channelCount(); ++c) {
    const std::string name = rig.channelName(c);
    const face::Rotator* rotator = rig.rotator(c);
    const auto [lo, hi] = channelRange(rig, c);
    float value = state_->contraction(name);
    if (v) {
      value = 0.0f;
      for (const face::ChannelValue& channel : v->channels)
        if (channel.channel == name) value = rotator ? channel.value * kDegree : channel.value;  // authored in degrees
    }
    channelSliders_[c]->setValue(hi > lo ? int(std::lround(100.0f * (value - lo) / (hi - lo))) : 0);
  }
  channelsTitle_->setText(v ? tr("<b>Muscles</b> (the viseme's own channels, saved with it)")
                            : tr("<b>Muscles</b> (a pose to look at, not saved)"));
  updating_ = false;
}

void ExpressionPanel::channelMoved(const std::string& channel, float value) {
  const face::Viseme* v = document_ ? document_->findViseme(editedViseme()) : nullptr;
  if (!v) return;
  face::Viseme after = *v;
  const face::FaceRig& rig = document_->face().rig;
  const auto index = rig.channel(channel);
  const bool rotator = index && rig.rotator(*index);
  const float written = rotator ? value / kDegree : value;
  // A mirrored muscle moves with its partner, as everywhere else in the editor.
  std::vector<std::string> names{channel};
  if (const auto* spec = document_->findLinear(channel); spec && !spec->mirror.empty()) names.push_back(spec->mirror);
  for (const std::string& name : names) {
    auto it = std::find_if(after.channels.begin(), after.channels.end(), [&](const face::ChannelValue& c) { return c.channel == name; });
    if (std::abs(written) < 1e-6f) {
      if (it != after.channels.end()) after.channels.erase(it);
    } else if (it != after.channels.end()) {
      it->value = written;
    } else {
      // Beside its partner, left first, so the file can say both as one <pair>.
      const bool left = name.ends_with("_left"), right = name.ends_with("_right");
      const std::string partner = left ? name.substr(0, name.size() - 5) + "_right"
                                  : right ? name.substr(0, name.size() - 6) + "_left" : std::string();
      auto at = std::find_if(after.channels.begin(), after.channels.end(),
                             [&](const face::ChannelValue& c) { return !partner.empty() && c.channel == partner; });
      if (at == after.channels.end()) after.channels.push_back({name, written, 0});
      else after.channels.insert(left ? at : at + 1, {name, written, 0});
    }
  }
  document_->undoStack()->push(new EditVisemeCommand(document_, *v, after, gesture_));
}

void ExpressionPanel::unitMoved(int id, int value) {
  if (updating_ || !document_) return;
  if (const face::Viseme* v = editedViseme() > 0 ? document_->findViseme(editedViseme()) : nullptr) {
    face::Viseme after = *v;
    if (value == 0) after.actionUnits.erase(id);
    else after.actionUnits[id] = float(value) / 100.0f;
    document_->undoStack()->push(new EditVisemeCommand(document_, *v, after, gesture_));
    return;
  }
  const face::Expression* e = document_->findExpression(editedExpression());
  if (!e) {
    state_->setActionUnit(id, float(value) / 100.0f);
    return;
  }
  face::Expression after = *e;
  if (value == 0) after.actionUnits.erase(id);
  else after.actionUnits[id] = float(value) / 100.0f;
  after.base.clear();  // edited: its own units now, no longer its base at an intensity
  if (after.actionUnits.empty()) {
    showUnits();  // an expression needs an action unit; the runtime would refuse it empty
    return;
  }
  document_->undoStack()->push(new EditExpressionCommand(document_, *e, after, gesture_));
}

void ExpressionPanel::addExpression() {
  if (!document_) return;
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("New expression"), tr("Name (letters, digits and _):"), QLineEdit::Normal,
                                             QString(), &ok).trimmed();
  if (!ok || name.isEmpty()) return;
  static const QRegularExpression valid(QStringLiteral("^[A-Za-z][A-Za-z0-9_]*$"));
  if (!valid.match(name).hasMatch() || document_->findExpression(name.toStdString())) {
    QMessageBox::warning(this, tr("New expression"),
                         document_->findExpression(name.toStdString()) ? tr("There is already an expression named %1.").arg(name)
                                                                       : tr("'%1' is not a name: use letters, digits and _.").arg(name));
    return;
  }
  face::Expression e;
  e.name = name.toStdString();
  for (auto& [id, slider] : unitSliders_)
    if (slider->value() > 0) e.actionUnits[id] = float(slider->value()) / 100.0f;
  if (e.actionUnits.empty()) {
    QMessageBox::information(this, tr("New expression"), tr("Move the action-unit sliders first: an expression is made from them."));
    return;
  }
  document_->undoStack()->push(new EditExpressionCommand(document_, std::nullopt, e));
  shown_->setCurrentIndex(shown_->findData(QStringLiteral("expression:") + name));
}

void ExpressionPanel::deleteExpression() {
  if (!document_) return;
  const face::Expression* e = document_->findExpression(editedExpression());
  if (!e) return;
  const face::Expression gone = *e;
  shown_->setCurrentIndex(0);
  document_->undoStack()->push(new EditExpressionCommand(document_, gone, std::nullopt));
}

void ExpressionPanel::contactSheet(bool visemes) {
  if (!document_) return;
  render::RenderOptions options;
  options.width = 320;
  options.height = 320;
  auto renderer = render::OffscreenRenderer::create(options);
  if (!renderer) {
    QMessageBox::warning(this, tr("Contact sheet"), QString::fromStdString(renderer.error().message));
    return;
  }
  if (Status loaded = (*renderer)->load(document_->avatar()); !loaded) {
    QMessageBox::warning(this, tr("Contact sheet"), QString::fromStdString(loaded.error().message));
    return;
  }
  QProgressDialog progress(tr("Drawing the contact sheet…"), QString(), 0, 1, this);
  progress.setWindowModality(Qt::WindowModal);
  const render::Camera camera = render::frameAvatar(document_->avatar(), render::CameraPreset::Face, 1.0f);
  auto sheet = render::drawFaceSheet(**renderer, document_->avatar(), document_->face(),
                                     visemes ? render::FaceSheet::Visemes : render::FaceSheet::Expressions, camera,
                                     [&](std::size_t done, std::size_t total) {
                                       progress.setMaximum(int(total));
                                       progress.setValue(int(done));
                                     });
  if (!sheet) {
    QMessageBox::warning(this, tr("Contact sheet"), QString::fromStdString(sheet.error().message));
    return;
  }
  const QImage image(sheet->rgba.data(), sheet->width, sheet->height, QImage::Format_RGBA8888);
  auto* dialog = new QDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(visemes ? tr("Visemes") : tr("Expressions"));
  auto* label = new QLabel;
  label->setPixmap(QPixmap::fromImage(image.scaledToWidth(std::min(1200, sheet->width), Qt::SmoothTransformation)));
  auto* scroll = new QScrollArea;
  scroll->setWidget(label);
  auto* save = new QPushButton(tr("Save PNG…"));
  const render::Image kept = *sheet;
  connect(save, &QPushButton::clicked, dialog, [dialog, kept] {
    const QString file = QFileDialog::getSaveFileName(dialog, tr("Save contact sheet"), QString(), tr("PNG (*.png)"));
    if (file.isEmpty()) return;
    if (Status written = render::writePng(kept, file.toStdString()); !written)
      QMessageBox::warning(dialog, tr("Save contact sheet"), QString::fromStdString(written.error().message));
  });
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(scroll, 1);
  layout->addWidget(save);
  dialog->resize(1000, 700);
  dialog->show();
}

}  // namespace avatara::editor
