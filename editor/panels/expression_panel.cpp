#include "editor/panels/expression_panel.h"

#include <QComboBox>
#include <QDialog>
#include <QFileDialog>
#include <QFormLayout>
#include <QImage>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QVBoxLayout>

#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "render/camera.h"
#include "render/face_sheet.h"
#include "render/offscreen_renderer.h"

namespace avatara::editor {

ExpressionPanel::ExpressionPanel(EditorState* state, QWidget* parent)
    : QWidget(parent), state_(state), shown_(new QComboBox), intensity_(new QSlider(Qt::Horizontal)), units_(new QVBoxLayout) {
  shown_->setObjectName(QStringLiteral("shownExpression"));
  intensity_->setObjectName(QStringLiteral("expressionIntensity"));
  intensity_->setRange(0, 100);
  intensity_->setValue(100);
  auto* sheetExpressions = new QPushButton(tr("Expression sheet…"));
  auto* sheetVisemes = new QPushButton(tr("Viseme sheet…"));
  auto* neutral = new QPushButton(tr("Neutral"));
  auto* form = new QFormLayout;
  form->addRow(tr("Show"), shown_);
  form->addRow(tr("Intensity"), intensity_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(neutral);
  buttons->addWidget(sheetExpressions);
  buttons->addWidget(sheetVisemes);
  auto* unitsBox = new QWidget;
  unitsBox->setLayout(units_);
  auto* scroll = new QScrollArea;
  scroll->setWidget(unitsBox);
  scroll->setWidgetResizable(true);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(new QLabel(tr("<b>Action units</b>")));
  layout->addWidget(scroll, 1);
  connect(shown_, &QComboBox::currentIndexChanged, this, &ExpressionPanel::applyShown);
  connect(intensity_, &QSlider::valueChanged, this, &ExpressionPanel::applyShown);
  connect(neutral, &QPushButton::clicked, this, [this] {
    shown_->setCurrentIndex(0);
    for (QSlider* s : unitSliders_) s->setValue(0);
    state_->clearPreview();
  });
  connect(sheetExpressions, &QPushButton::clicked, this, [this] { contactSheet(false); });
  connect(sheetVisemes, &QPushButton::clicked, this, [this] { contactSheet(true); });
}

void ExpressionPanel::setDocument(AvatarDocument* document) {
  document_ = document;
  reload();
}

void ExpressionPanel::reload() {
  const QSignalBlocker block(shown_);
  shown_->clear();
  shown_->addItem(tr("(none)"), QString());
  for (QSlider* s : unitSliders_) delete s->parentWidget();
  unitSliders_.clear();
  if (!document_) return;
  const face::FaceKnowledge& knowledge = document_->face().knowledge;
  for (const face::Expression& e : knowledge.expressions)
    shown_->addItem(QString::fromStdString(e.name), QStringLiteral("expression:") + QString::fromStdString(e.name));
  for (const face::Viseme& v : knowledge.visemes)
    shown_->addItem(tr("viseme %1 (%2 / %3)").arg(v.id).arg(QString::fromStdString(v.english), QString::fromStdString(v.mandarin)),
                    QStringLiteral("viseme:%1").arg(v.id));
  for (const face::ActionUnit& au : knowledge.actionUnits) {
    auto* row = new QWidget;
    auto* line = new QHBoxLayout(row);
    line->setContentsMargins(0, 0, 0, 0);
    auto* label = new QLabel(QStringLiteral("AU%1 %2").arg(au.id).arg(QString::fromStdString(au.name)));
    label->setMinimumWidth(150);
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setObjectName(QStringLiteral("au%1").arg(au.id));
    slider->setRange(0, 100);
    line->addWidget(label);
    line->addWidget(slider, 1);
    units_->addWidget(row);
    unitSliders_.push_back(slider);
    const int id = au.id;
    connect(slider, &QSlider::valueChanged, this, [this, id](int value) { state_->setActionUnit(id, float(value) / 100.0f); });
  }
  units_->addStretch(1);
}

void ExpressionPanel::applyShown() {
  const QString key = shown_->currentData().toString();
  const float intensity = float(intensity_->value()) / 100.0f;
  state_->showExpression(key.startsWith(QLatin1String("expression:")) ? key.mid(11).toStdString() : std::string(), intensity);
  state_->showViseme(key.startsWith(QLatin1String("viseme:")) ? key.mid(7).toInt() : 0, intensity);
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
