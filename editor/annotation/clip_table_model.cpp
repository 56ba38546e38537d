#include "editor/annotation/clip_table_model.h"

#include <set>

#include <QFileInfo>

#include "editor/document/motion_document.h"

namespace avatara::editor {

ClipTableModel::ClipTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ClipTableModel::setDocument(MotionDocument* document) {
  beginResetModel();
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  endResetModel();
  if (!document_) return;
  connect(document_, &MotionDocument::clipsChanged, this, [this] {
    beginResetModel();
    endResetModel();
  });
  connect(document_, &MotionDocument::unitsChanged, this, [this](long long clip) {
    if (const int row = rowOf(clip); row >= 0) emit dataChanged(index(row, Units), index(row, Functions));
  });
}

int ClipTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !document_ ? 0 : int(document_->clips().size());
}

int ClipTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

int ClipTableModel::rowOf(long long clip) const {
  if (!document_) return -1;
  const auto& clips = document_->clips();
  for (std::size_t i = 0; i < clips.size(); ++i)
    if (clips[i].id == clip) return int(i);
  return -1;
}

QVariant ClipTableModel::data(const QModelIndex& index, int role) const {
  if (!document_ || !index.isValid() || index.row() >= rowCount()) return {};
  const auto& clip = document_->clips()[std::size_t(index.row())];
  if (role == kClipIdRole) return clip.id;
  const motiondb::ClipUnits* units = document_->units(clip.id);
  if (role == Qt::ToolTipRole && index.column() == Source) return QString::fromStdString(clip.source);
  if (role == Qt::TextAlignmentRole && (index.column() == Id || index.column() == Frames || index.column() == Units))
    return int(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  switch (index.column()) {
    case Id: return clip.id;
    case Name: return QString::fromStdString(clip.name);
    case Frames: return qulonglong(clip.frames);
    case Units: return units ? int(units->units.size()) : 0;
    case Functions: {
      std::set<std::string> names;
      if (units)
        for (const auto& u : units->units)
          for (const auto& a : u.annotations) names.insert(a.function);
      QStringList list;
      for (const auto& n : names) list << QString::fromStdString(n);
      return list.join(QStringLiteral(", "));
    }
    case Source: return QFileInfo(QString::fromStdString(clip.source)).fileName();
    default: return {};
  }
}

QVariant ClipTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Id: return tr("Clip");
    case Name: return tr("Name");
    case Frames: return tr("Frames");
    case Units: return tr("Units");
    case Functions: return tr("Functions");
    case Source: return tr("Source");
    default: return {};
  }
}

}  // namespace avatara::editor
