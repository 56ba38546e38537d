#include "editor/panels/region_panel.h"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QListWidget>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "editor/commands/paint_region_command.h"
#include "editor/document/avatar_document.h"
#include "editor/editor_state.h"
#include "editor/tools/region_brush_tool.h"
#include "runtime/geometry/mesh.h"

namespace avatara::editor {

RegionPanel::RegionPanel(EditorState* state, QWidget* parent) : QWidget(parent), state_(state), list_(new QListWidget) {
  list_->setObjectName(QStringLiteral("regionList"));
  auto* mode = new QComboBox;
  mode->setObjectName(QStringLiteral("brushMode"));
  mode->addItems({tr("Add"), tr("Subtract"), tr("Smooth")});
  auto* radius = new QDoubleSpinBox;
  radius->setObjectName(QStringLiteral("brushRadius"));
  radius->setRange(0.001, 0.1);
  radius->setDecimals(3);
  radius->setSingleStep(0.001);
  radius->setSuffix(QStringLiteral(" m"));
  radius->setValue(double(state_->brush().radius));
  auto* strength = new QDoubleSpinBox;
  strength->setRange(0.01, 1.0);
  strength->setSingleStep(0.05);
  strength->setValue(double(state_->brush().strength));
  auto* falloff = new QDoubleSpinBox;
  falloff->setRange(0.0, 1.0);
  falloff->setSingleStep(0.1);
  falloff->setValue(double(state_->brush().falloff));
  auto* mirror = new QCheckBox(tr("Mirror in X"));
  mirror->setChecked(state_->brush().mirrorX);
  auto* add = new QPushButton(tr("New painted region"));
  add->setObjectName(QStringLiteral("newRegion"));
  auto* normalise = new QPushButton(tr("Normalise painted weights"));

  auto* form = new QFormLayout;
  form->addRow(tr("Brush"), mode);
  form->addRow(tr("Radius"), radius);
  form->addRow(tr("Strength"), strength);
  form->addRow(tr("Falloff"), falloff);
  form->addRow(mirror);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(list_, 1);
  layout->addWidget(add);
  layout->addLayout(form);
  layout->addWidget(normalise);

  connect(list_, &QListWidget::currentTextChanged, this, [this](const QString& name) { state_->selectRegion(name.toStdString()); });
  connect(mode, &QComboBox::currentIndexChanged, this, [this](int i) { state_->brush().mode = BrushMode(i); });
  connect(radius, &QDoubleSpinBox::valueChanged, this, [this](double v) { state_->brush().radius = float(v); });
  connect(strength, &QDoubleSpinBox::valueChanged, this, [this](double v) { state_->brush().strength = float(v); });
  connect(falloff, &QDoubleSpinBox::valueChanged, this, [this](double v) { state_->brush().falloff = float(v); });
  connect(mirror, &QCheckBox::toggled, this, [this](bool on) { state_->brush().mirrorX = on; });
  connect(add, &QPushButton::clicked, this, &RegionPanel::newRegion);
  connect(state_, &EditorState::selectionChanged, this, &RegionPanel::reload);
  connect(normalise, &QPushButton::clicked, this, &RegionPanel::normalise);
}

void RegionPanel::setDocument(AvatarDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) {
    connect(document_, &AvatarDocument::regionChanged, this, &RegionPanel::reload);
    connect(document_, &AvatarDocument::layoutChanged, this, &RegionPanel::reload);
  }
  reload();
}

void RegionPanel::reload() {
  const QString current = QString::fromStdString(state_->selectedRegion());
  QStringList names;
  if (document_)
    for (const face::NamedRegion& region : document_->layout().regions) names << QString::fromStdString(region.name);
  QStringList shown;
  for (int i = 0; i < list_->count(); ++i) shown << list_->item(i)->text();
  if (shown != names) {
    const QSignalBlocker block(list_);
    list_->clear();
    list_->addItems(names);
  }
  const auto found = list_->findItems(current, Qt::MatchExactly);
  if (!found.isEmpty()) {
    const QSignalBlocker block(list_);
    list_->setCurrentItem(found.front());
  }
}

void RegionPanel::newRegion() {
  if (!document_) return;
  // Named by the next free number; the first stroke gives it weights.
  std::string name;
  for (int n = 1; name.empty() || document_->layout().findRegion(name); ++n) name = "painted_" + std::to_string(n);
  const geometry::Mesh& mesh = document_->avatar().meshAt(document_->faceMesh())->mesh;
  // A region needs a shape: a painted layer with nothing painted yet reads as an empty region,
  // so the new one starts as a tiny sphere at the face's centre that painting then extends.
  face::NamedRegion region{name, {}};
  model::RegionShape seed;
  seed.kind = model::RegionShape::Kind::Sphere;
  seed.a = mesh.bounds().center();
  seed.radius = 1e-4f;
  region.definition.include.push_back(model::RegionGroup{{seed}});
  document_->undoStack()->push(new PaintRegionCommand(document_, -1, std::nullopt, region));
  state_->selectRegion(name);
  reload();
}

void RegionPanel::normalise() {
  if (!document_) return;
  const face::NamedRegion* region = document_->layout().findRegion(state_->selectedRegion());
  if (!region || !region->definition.painted()) return;
  const geometry::Mesh& mesh = document_->avatar().meshAt(document_->faceMesh())->mesh;
  std::vector<float> weights = paintedWeights(region, mesh.vertexCount());
  const float most = *std::max_element(weights.begin(), weights.end());
  if (most <= 0.0f || most == 1.0f) return;
  for (float& w : weights) w /= most;
  document_->undoStack()->push(new PaintRegionCommand(document_, -2, *region,
                                                      withPaintedWeights(region, region->name, weights, geometry::meshSignature(mesh))));
}

}  // namespace avatara::editor
