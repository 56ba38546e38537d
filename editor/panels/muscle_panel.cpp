#include "editor/panels/muscle_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QSlider>
#include <QUndoStack>
#include <QVBoxLayout>

#include "editor/commands/change_muscle_value_command.h"
#include "editor/commands/remove_muscle_command.h"
#include "editor/commands/set_mirroring_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/panels/muscle_list_model.h"
#include "editor/tools/muscle_drag.h"
#include "runtime/core/angles.h"

namespace avatara::editor {

namespace {

QDoubleSpinBox* spin(const QString& name, double lo, double hi, int decimals, double step, const QString& suffix) {
  auto* box = new QDoubleSpinBox;
  box->setObjectName(name);
  box->setRange(lo, hi);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setSuffix(suffix);
  // Applied on Enter, a step or leaving the box (one command, not one per key); checked as
  // typed (MusclePanel::check).
  box->setKeyboardTracking(false);
  return box;
}

QString point(const glm::vec3& p) { return QStringLiteral("%1  %2  %3").arg(p.x, 0, 'f', 4).arg(p.y, 0, 'f', 4).arg(p.z, 0, 'f', 4); }

}  // namespace

MusclePanel::MusclePanel(EditorState* state, QWidget* parent) : QWidget(parent), state_(state), model_(new MuscleListModel(this)) {
  list_ = new QListView;
  list_->setObjectName(QStringLiteral("muscleList"));
  list_->setModel(model_);
  list_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  title_ = new QLabel;
  title_->setObjectName(QStringLiteral("muscleTitle"));
  title_->setWordWrap(true);
  ends_ = new QLabel;
  ends_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problem_ = new QLabel;
  problem_->setObjectName(QStringLiteral("muscleProblem"));
  problem_->setStyleSheet(QStringLiteral("color: #e05050;"));
  problem_->setWordWrap(true);
  // Ranges wider than the runtime accepts, so that a wrong value can be typed and shown wrong.
  zoneAngle_ = spin(QStringLiteral("zoneAngle"), -360, 360, 1, 1, QStringLiteral(" °"));
  innerRadius_ = spin(QStringLiteral("innerRadius"), -1, 1, 4, 0.001, QStringLiteral(" m"));
  outerRadius_ = spin(QStringLiteral("outerRadius"), -1, 1, 4, 0.001, QStringLiteral(" m"));
  elasticity_ = spin(QStringLiteral("elasticity"), -1, 1, 4, 0.0005, QStringLiteral(" m"));
  mirrored_ = new QCheckBox(tr("Mirrored across the symmetry plane"));
  mirrored_->setObjectName(QStringLiteral("mirrored"));
  contraction_ = new QSlider(Qt::Horizontal);
  contraction_->setObjectName(QStringLiteral("contraction"));
  contraction_->setRange(0, 100);
  delete_ = new QPushButton(tr("Delete muscle"));
  depth_ = spin(QStringLiteral("attachmentDepth"), 0.0, 0.05, 4, 0.001, QStringLiteral(" m"));
  depth_->setValue(state_->attachmentDepth());
  mirrorNew_ = new QCheckBox(tr("Mirror new muscles"));
  mirrorNew_->setChecked(state_->mirrorNewMuscles());
  influence_ = new QCheckBox(tr("Show influence"));
  influence_->setObjectName(QStringLiteral("influence"));
  influence_->setChecked(state_->influenceOverlay());

  auto* form = new QFormLayout;
  form->addRow(title_);
  form->addRow(tr("V1 / V2"), ends_);
  form->addRow(tr("Zone angle Ω"), zoneAngle_);
  form->addRow(tr("Inner radius Rs"), innerRadius_);
  form->addRow(tr("Outer radius Rf"), outerRadius_);
  form->addRow(tr("Elasticity K"), elasticity_);
  form->addRow(mirrored_);
  form->addRow(tr("Contraction"), contraction_);
  form->addRow(problem_);
  form->addRow(delete_);
  auto* settings = new QFormLayout;
  settings->addRow(tr("Attachment depth"), depth_);
  settings->addRow(mirrorNew_);
  settings->addRow(influence_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(list_, 1);
  layout->addLayout(form);
  layout->addWidget(new QLabel(tr("<b>Muscle tool</b>")));
  layout->addLayout(settings);

  connect(list_->selectionModel(), &QItemSelectionModel::currentChanged, this, [this](const QModelIndex& index) {
    if (!updating_) state_->selectMuscle(index.data().toString().toStdString());
  });
  connect(state_, &EditorState::selectionChanged, this, &MusclePanel::showSelection);
  connect(state_, &EditorState::previewChanged, this, [this] {
    if (updating_) return;
    const QSignalBlocker block(contraction_);
    contraction_->setValue(int(std::lround(state_->contraction(state_->selectedMuscle()) * 100.0f)));
  });
  for (QDoubleSpinBox* box : {zoneAngle_, innerRadius_, outerRadius_, elasticity_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, &MusclePanel::valueEdited);
    // The spin box's own textChanged waits for Enter without keyboard tracking; its editor's
    // signal comes with every key.
    connect(box->findChild<QLineEdit*>(), &QLineEdit::textEdited, this, [this] {
      if (!updating_) check();
    });
  }
  connect(contraction_, &QSlider::valueChanged, this, [this](int value) {
    if (!updating_) state_->setContraction(state_->selectedMuscle(), float(value) / 100.0f);
  });
  connect(mirrored_, &QCheckBox::toggled, this, [this](bool on) {
    if (updating_ || !document_) return;
    if (auto owner = document_->ownerOf(state_->selectedMuscle()))
      document_->undoStack()->push(new SetMirroringCommand(document_, owner->name, on));
  });
  connect(delete_, &QPushButton::clicked, this, &MusclePanel::deleteSelected);
  connect(depth_, &QDoubleSpinBox::valueChanged, this, [this](double v) { state_->setAttachmentDepth(float(v)); });
  connect(mirrorNew_, &QCheckBox::toggled, this, [this](bool on) { state_->setMirrorNewMuscles(on); });
  connect(influence_, &QCheckBox::toggled, this, [this](bool on) { state_->setInfluenceOverlay(on); });
  showSelection();
}

void MusclePanel::setDocument(AvatarDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  model_->setDocument(document);
  if (document_) connect(document_, &AvatarDocument::faceRebound, this, &MusclePanel::showSelection);
  showSelection();
}

void MusclePanel::showSelection() {
  updating_ = true;
  const face::LinearMuscleSpec* spec = document_ ? boundMuscle(*document_, state_->selectedMuscle()) : nullptr;
  for (QWidget* w : std::initializer_list<QWidget*>{zoneAngle_, innerRadius_, outerRadius_, elasticity_, mirrored_, contraction_, delete_})
    w->setEnabled(spec != nullptr);
  if (spec) {
    const auto owner = document_->ownerOf(spec->muscle.name);
    const face::LinearMuscleSpec* owned = owner ? document_->findLinear(owner->name) : nullptr;
    title_->setText(QStringLiteral("<b>%1</b> %2").arg(QString::fromStdString(spec->muscle.name),
                                                       owner && owner->mirrored ? tr("(mirrors %1)").arg(QString::fromStdString(owner->name)) : QString()));
    ends_->setText(point(spec->muscle.attachment) + QStringLiteral("\n") + point(spec->muscle.insertion));
    zoneAngle_->setValue(double(degrees(spec->muscle.zoneAngle)));
    innerRadius_->setValue(double(spec->muscle.innerRadius));
    outerRadius_->setValue(double(spec->muscle.outerRadius));
    elasticity_->setValue(double(spec->muscle.elasticity));
    mirrored_->setChecked(owned && !owned->mirror.empty());
    mirrored_->setEnabled(owned && owned->side != face::Side::Centre);
    contraction_->setValue(int(std::lround(state_->contraction(spec->muscle.name) * 100.0f)));
    const QModelIndex index = model_->indexOf(QString::fromStdString(spec->muscle.name));
    list_->setCurrentIndex(index);
    list_->scrollTo(index);
  } else {
    title_->setText(tr("No muscle selected: pick one in the list or the view, or place one with the muscle tool (M)"));
    ends_->clear();
  }
  for (QDoubleSpinBox* box : {zoneAngle_, innerRadius_, outerRadius_, elasticity_}) box->setStyleSheet({});
  problem_->clear();
  updating_ = false;
}

bool MusclePanel::check() {
  // What is typed, not yet applied: the spin boxes' text as they would read it.
  auto typed = [](QDoubleSpinBox* box) { return box->valueFromText(box->cleanText()); };
  const double omega = typed(zoneAngle_), rs = typed(innerRadius_), rf = typed(outerRadius_), k = typed(elasticity_);
  // The runtime's own limits (face/muscle_layout.cpp), said where the value is typed.
  QString problem;
  QDoubleSpinBox* wrong = nullptr;
  if (!(omega > 0.0 && omega < 180.0)) problem = tr("Ω must be between 0° and 180°"), wrong = zoneAngle_;
  else if (!(rs > 0.0)) problem = tr("Rs must be positive"), wrong = innerRadius_;
  else if (!(rf > rs)) problem = tr("Rf must exceed Rs"), wrong = outerRadius_;
  else if (!(k >= 0.0)) problem = tr("K must not be negative"), wrong = elasticity_;
  for (QDoubleSpinBox* box : {zoneAngle_, innerRadius_, outerRadius_, elasticity_})
    box->setStyleSheet(box == wrong ? QStringLiteral("background: #6a2020; color: white;") : QString());
  problem_->setText(problem);
  return wrong == nullptr;
}

void MusclePanel::valueEdited() {
  if (updating_ || !document_) return;
  const auto owner = document_->ownerOf(state_->selectedMuscle());
  if (!owner || !check()) return;
  const face::LinearMuscleSpec spec = *document_->findLinear(owner->name);
  const double omega = zoneAngle_->value(), rs = innerRadius_->value(), rf = outerRadius_->value(), k = elasticity_->value();
  const std::pair<MuscleValue, float> values[] = {{MuscleValue::ZoneAngle, float(omega) * kDegree},
                                                  {MuscleValue::InnerRadius, float(rs)},
                                                  {MuscleValue::OuterRadius, float(rf)},
                                                  {MuscleValue::Elasticity, float(k)}};
  for (const auto& [which, value] : values) {
    // Spin boxes show rounded values: only the one the user changed differs beyond rounding.
    const float current = valueOf(spec.muscle, which);
    const float tolerance = which == MuscleValue::ZoneAngle ? 0.051f * kDegree : 0.00005f;
    if (std::abs(current - value) > tolerance) {
      document_->undoStack()->push(new ChangeMuscleValueCommand(document_, *document_->findLinear(owner->name), which, value));
    }
  }
}

void MusclePanel::deleteSelected() {
  if (!document_) return;
  const auto owner = document_->ownerOf(state_->selectedMuscle());
  if (!owner) return;
  document_->undoStack()->push(new RemoveMuscleCommand(document_, *document_->findLinear(owner->name)));
  state_->selectMuscle({});
}

}  // namespace avatara::editor
