#include "editor/panels/rotator_panel.h"

#include <cmath>

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QSlider>
#include <QUndoStack>
#include <QVBoxLayout>

#include "editor/commands/edit_rotator_command.h"
#include "editor/commands/edit_sphincter_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "runtime/core/angles.h"

namespace avatara::editor {

namespace {

QDoubleSpinBox* spin(const char* name, double lo, double hi, int decimals, double step) {
  auto* box = new QDoubleSpinBox;
  box->setObjectName(QString::fromLatin1(name));
  box->setRange(lo, hi);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setKeyboardTracking(false);
  return box;
}

const face::RotatorSpec* boundRotator(const AvatarDocument& document, const std::string& name) {
  for (const face::RotatorSpec& spec : document.face().layout.rotators)
    if (spec.rotator.name == name) return &spec;
  return nullptr;
}

}  // namespace

RotatorPanel::RotatorPanel(EditorState* state, QWidget* parent) : QWidget(parent), state_(state), list_(new QListWidget) {
  list_->setObjectName(QStringLiteral("rotatorList"));
  title_ = new QLabel;
  title_->setWordWrap(true);
  problem_ = new QLabel;
  problem_->setStyleSheet(QStringLiteral("color: #e05050;"));
  problem_->setWordWrap(true);
  x_ = spin("pivotX", -10, 10, 4, 0.001);
  y_ = spin("pivotY", -10, 10, 4, 0.001);
  z_ = spin("pivotZ", -10, 10, 4, 0.001);
  first_ = spin("first", -360, 360, 4, 0.5);
  second_ = spin("second", -360, 360, 4, 0.5);
  elasticity_ = spin("sphincterElasticity", -1, 2, 3, 0.05);
  push_ = spin("push", -0.05, 0.05, 4, 0.0005);
  firstLabel_ = new QLabel;
  secondLabel_ = new QLabel;
  preview_ = new QSlider(Qt::Horizontal);
  preview_->setObjectName(QStringLiteral("rotatorPreview"));
  preview_->setRange(0, 100);
  auto* form = new QFormLayout;
  form->addRow(title_);
  form->addRow(tr("x"), x_);
  form->addRow(tr("y"), y_);
  form->addRow(tr("z"), z_);
  form->addRow(firstLabel_, first_);
  form->addRow(secondLabel_, second_);
  form->addRow(tr("Elasticity"), elasticity_);
  form->addRow(tr("Push"), push_);
  form->addRow(tr("Preview"), preview_);
  form->addRow(problem_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(list_, 1);
  layout->addLayout(form);
  connect(list_, &QListWidget::currentTextChanged, this, [this](const QString& name) {
    if (!updating_) state_->selectRotator(name.toStdString());
  });
  connect(state_, &EditorState::selectionChanged, this, &RotatorPanel::showSelection);
  for (QDoubleSpinBox* box : {x_, y_, z_, first_, second_, elasticity_, push_})
    connect(box, &QDoubleSpinBox::valueChanged, this, &RotatorPanel::edited);
  connect(preview_, &QSlider::valueChanged, this, &RotatorPanel::previewed);
  showSelection();
}

void RotatorPanel::setDocument(AvatarDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) connect(document_, &AvatarDocument::faceRebound, this, &RotatorPanel::reload);
  reload();
}

void RotatorPanel::reload() {
  QStringList names;
  if (document_) {
    for (const face::RotatorSpec& spec : document_->face().layout.rotators) names << QString::fromStdString(spec.rotator.name);
    for (const face::SphincterSpec& spec : document_->layout().sphincters) names << QString::fromStdString(spec.muscle.name);
  }
  QStringList shown;
  for (int i = 0; i < list_->count(); ++i) shown << list_->item(i)->text();
  if (shown != names) {
    const QSignalBlocker block(list_);
    list_->clear();
    list_->addItems(names);
  }
  showSelection();
}

void RotatorPanel::showSelection() {
  updating_ = true;
  const std::string& name = state_->selectedRotator();
  const face::RotatorSpec* rotator = document_ ? boundRotator(*document_, name) : nullptr;
  const face::SphincterSpec* sphincter = document_ ? document_->findSphincter(name) : nullptr;
  for (QWidget* w : std::initializer_list<QWidget*>{x_, y_, z_, first_, second_, preview_}) w->setEnabled(rotator || sphincter);
  elasticity_->setEnabled(sphincter != nullptr);
  push_->setEnabled(sphincter != nullptr);
  const auto found = list_->findItems(QString::fromStdString(name), Qt::MatchExactly);
  if (!found.isEmpty()) list_->setCurrentItem(found.front());
  if (rotator) {
    const auto owner = document_->rotatorOwner(name);
    title_->setText(QStringLiteral("<b>%1</b> %2").arg(QString::fromStdString(name),
                                                       owner && owner->mirrored ? tr("(mirrors %1)").arg(QString::fromStdString(owner->name)) : QString()));
    firstLabel_->setText(tr("Smallest angle (°)"));
    secondLabel_->setText(tr("Largest angle (°)"));
    x_->setValue(rotator->rotator.pivot.x);
    y_->setValue(rotator->rotator.pivot.y);
    z_->setValue(rotator->rotator.pivot.z);
    first_->setValue(double(degrees(rotator->rotator.minAngle)));
    second_->setValue(double(degrees(rotator->rotator.maxAngle)));
    const float range = rotator->rotator.maxAngle - rotator->rotator.minAngle;
    preview_->setValue(range > 0 ? int(std::lround((state_->contraction(name) - rotator->rotator.minAngle) / range * 100.0f)) : 0);
  } else if (sphincter) {
    title_->setText(QStringLiteral("<b>%1</b>").arg(QString::fromStdString(name)));
    firstLabel_->setText(tr("Semi-axis x (m)"));
    secondLabel_->setText(tr("Semi-axis y (m)"));
    x_->setValue(sphincter->muscle.center.x);
    y_->setValue(sphincter->muscle.center.y);
    z_->setValue(sphincter->muscle.center.z);
    first_->setValue(sphincter->muscle.semiAxes.x);
    second_->setValue(sphincter->muscle.semiAxes.y);
    elasticity_->setValue(sphincter->muscle.elasticity);
    push_->setValue(sphincter->muscle.push);
    preview_->setValue(int(std::lround(state_->contraction(name) * 100.0f)));
  } else {
    title_->setText(tr("Pick the jaw, an eyelid or the sphincter: here, or with the pivot (P) and orbicularis (O) tools"));
  }
  problem_->clear();
  updating_ = false;
}

void RotatorPanel::edited() {
  if (updating_ || !document_) return;
  const std::string& name = state_->selectedRotator();
  QString problem;
  if (const auto owner = document_->rotatorOwner(name)) {
    face::RotatorSpec after = *document_->findRotator(owner->name);
    const glm::vec3 pivot(float(x_->value()), float(y_->value()), float(z_->value()));
    after.rotator.pivot = owner->mirrored ? face::mirrorPoint(pivot, document_->layout().symmetryX) : pivot;
    const double lo = first_->value(), hi = second_->value();
    // The runtime's limits (face/muscle_layout.cpp).
    if (lo > hi) problem = tr("the smallest angle must not exceed the largest");
    else if (std::abs(lo) > 90.0 || std::abs(hi) > 90.0) problem = tr("angles must be within ±90°");
    after.rotator.minAngle = float(lo) * kDegree;
    after.rotator.maxAngle = float(hi) * kDegree;
    if (problem.isEmpty() && !(after == *document_->findRotator(owner->name)))
      document_->undoStack()->push(new EditRotatorCommand(document_, *document_->findRotator(owner->name), after));
  } else if (const face::SphincterSpec* spec = document_->findSphincter(name)) {
    face::SphincterSpec after = *spec;
    after.muscle.center = glm::vec3(float(x_->value()), float(y_->value()), float(z_->value()));
    after.muscle.semiAxes = glm::vec2(float(first_->value()), float(second_->value()));
    after.muscle.elasticity = float(elasticity_->value());
    after.muscle.push = float(push_->value());
    if (!(after.muscle.semiAxes.x > 0.0f && after.muscle.semiAxes.y > 0.0f)) problem = tr("the semi-axes must be positive");
    else if (after.muscle.elasticity < 0.0f || after.muscle.elasticity > 1.0f) problem = tr("the elasticity must be in [0, 1]");
    if (problem.isEmpty() && !(after == *spec)) document_->undoStack()->push(new EditSphincterCommand(document_, *spec, after));
  }
  problem_->setText(problem);
}

void RotatorPanel::previewed(int value) {
  if (updating_ || !document_) return;
  const std::string& name = state_->selectedRotator();
  if (const face::RotatorSpec* rotator = boundRotator(*document_, name)) {
    const float t = float(value) / 100.0f;
    state_->setContraction(name, rotator->rotator.minAngle + t * (rotator->rotator.maxAngle - rotator->rotator.minAngle));
  } else if (document_->findSphincter(name)) {
    state_->setContraction(name, float(value) / 100.0f);
  }
}

}  // namespace avatara::editor
