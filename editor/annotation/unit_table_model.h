// The units table: one row per unit of the chosen clip with the data the timeline shows —
// frames, kind, function, stroke, annotator, comment — for keyboard-only work. The function,
// annotator and comment of a unit's first annotation are edited in place, each edit one undo
// step; a function outside the taxonomy is refused.
#pragma once

#include <QAbstractTableModel>

namespace avatara::editor {

class MotionDocument;

class UnitTableModel final : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Id, First, Last, Seconds, Kind, Function, Stroke, Annotator, Comment, ColumnCount };
  static constexpr int kUnitIdRole = Qt::UserRole + 1;

  explicit UnitTableModel(QObject* parent = nullptr);
  void setDocument(MotionDocument* document);
  void setClip(long long clip);
  long long clip() const { return clip_; }
  int rowOf(long long unit) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  MotionDocument* document_ = nullptr;
  long long clip_ = 0;
};

}  // namespace avatara::editor
