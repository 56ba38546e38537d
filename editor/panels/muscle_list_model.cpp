#include "editor/panels/muscle_list_model.h"

#include <QFont>

#include "editor/document/avatar_document.h"

namespace avatara::editor {

MuscleListModel::MuscleListModel(QObject* parent) : QAbstractListModel(parent) {}

void MuscleListModel::setDocument(AvatarDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) connect(document_, &AvatarDocument::faceRebound, this, &MuscleListModel::reload);
  reload();
}

void MuscleListModel::reload() {
  QStringList names;
  if (document_)
    for (const auto& spec : document_->boundLinear()) names << QString::fromStdString(spec.muscle.name);
  if (names == names_) return;
  beginResetModel();
  names_ = std::move(names);
  endResetModel();
}

int MuscleListModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(names_.size()); }

QVariant MuscleListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= names_.size() || !document_) return {};
  const QString& name = names_[index.row()];
  const auto owner = document_->ownerOf(name.toStdString());
  switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole: return name;
    case Qt::FontRole:
      if (owner && owner->mirrored) {
        QFont font;
        font.setItalic(true);
        return font;
      }
      return {};
    case Qt::ToolTipRole:
      if (owner && owner->mirrored) return tr("Mirrors %1: edit either side").arg(QString::fromStdString(owner->name));
      return {};
    default: return {};
  }
}

QModelIndex MuscleListModel::indexOf(const QString& muscle) const {
  const auto row = names_.indexOf(muscle);
  return row < 0 ? QModelIndex() : index(int(row));
}

}  // namespace avatara::editor
