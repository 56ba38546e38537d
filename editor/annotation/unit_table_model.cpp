#include "editor/annotation/unit_table_model.h"

#include "editor/document/motion_document.h"

namespace avatara::editor {

UnitTableModel::UnitTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void UnitTableModel::setDocument(MotionDocument* document) {
  beginResetModel();
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  clip_ = 0;
  endResetModel();
  if (!document_) return;
  connect(document_, &MotionDocument::unitsChanged, this, [this](long long clip) {
    if (clip != clip_) return;
    beginResetModel();
    endResetModel();
  });
  connect(document_, &MotionDocument::clipsChanged, this, [this] {
    beginResetModel();
    if (!document_->units(clip_)) clip_ = 0;
    endResetModel();
  });
}

void UnitTableModel::setClip(long long clip) {
  beginResetModel();
  clip_ = clip;
  endResetModel();
}

int UnitTableModel::rowCount(const QModelIndex& parent) const {
  if (parent.isValid() || !document_) return 0;
  const motiondb::ClipUnits* units = document_->units(clip_);
  return units ? int(units->units.size()) : 0;
}

int UnitTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

int UnitTableModel::rowOf(long long unit) const {
  const motiondb::ClipUnits* units = document_ ? document_->units(clip_) : nullptr;
  if (!units) return -1;
  for (std::size_t i = 0; i < units->units.size(); ++i)
    if (units->units[i].id == unit) return int(i);
  return -1;
}

QVariant UnitTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const motiondb::UnitRow& u = document_->units(clip_)->units[std::size_t(index.row())];
  if (role == kUnitIdRole) return u.id;
  if (role == Qt::TextAlignmentRole && index.column() <= Seconds) return int(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  const float fps = document_->database().framesPerSecond();
  const motiondb::AnnotationRow* a = u.annotations.empty() ? nullptr : &u.annotations.front();
  switch (index.column()) {
    case Id: return u.id;
    case First: return qulonglong(u.first);
    case Last: return qulonglong(u.last);
    case Seconds: return QString::number(double(u.last - u.first) / fps, 'f', 2);
    case Kind: return QString::fromStdString(u.kind);
    case Function: {
      if (!a) return QString();
      QString text = QString::fromStdString(a->function);
      if (role == Qt::DisplayRole && u.annotations.size() > 1) text += tr(" (+%1)").arg(u.annotations.size() - 1);
      return text;
    }
    case Stroke: {
      auto it = u.phases.find("stroke");
      return it == u.phases.end() ? QString() : QString::number(double(it->second - float(u.first)) / fps, 'f', 3);
    }
    case Annotator: return a ? QString::fromStdString(a->annotator) : QString();
    case Comment: return a ? QString::fromStdString(a->note) : QString();
    default: return {};
  }
}

Qt::ItemFlags UnitTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (!index.isValid() || !document_ || !document_->readOnlyReason().isEmpty()) return f;
  const motiondb::UnitRow& u = document_->units(clip_)->units[std::size_t(index.row())];
  // A unit without an annotation gets one through its function; the others need one first.
  if (index.column() == Function || (!u.annotations.empty() && (index.column() == Annotator || index.column() == Comment)))
    f |= Qt::ItemIsEditable;
  return f;
}

bool UnitTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid() || !(flags(index) & Qt::ItemIsEditable)) return false;
  motiondb::ClipUnits next = *document_->units(clip_);
  motiondb::UnitRow& u = next.units[std::size_t(index.row())];
  const QString text = value.toString().trimmed();
  if (index.column() == Function) {
    if (!document_->isFunction(text)) {
      emit document_->refused(tr("'%1' is not a function of the taxonomy").arg(text));
      return false;
    }
    if (!u.annotations.empty() && u.annotations.front().function == text.toStdString()) return true;
    if (u.annotations.empty()) {
      // A first annotation: the database estimates its sync points from the motion.
      const long long unit = u.id;
      return document_->edit(tr("Annotate unit %1 as %2").arg(unit).arg(text), clip_, [&]() -> Status {
        AVATARA_CHECK(document_->database().annotate(unit, text.toStdString(), 1.0f, qEnvironmentVariable("USER").toStdString(), ""));
        return success();
      });
    }
    u.annotations.front().function = text.toStdString();
    return document_->replace(tr("Change unit %1 to %2").arg(u.id).arg(text), clip_, next);
  }
  auto& a = u.annotations.front();
  (index.column() == Annotator ? a.annotator : a.note) = text.toStdString();
  return document_->replace(index.column() == Annotator ? tr("Set annotator of unit %1").arg(u.id) : tr("Comment on unit %1").arg(u.id),
                            clip_, next);
}

QVariant UnitTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  static const char* const names[] = {"Unit", "First", "Last", "Seconds", "Kind", "Function", "Stroke (s)", "Annotator", "Comment"};
  return section >= 0 && section < ColumnCount ? tr(names[section]) : QVariant();
}

}  // namespace avatara::editor
