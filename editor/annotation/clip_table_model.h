// The clip browser's rows: each clip of the open unit database with its source file, frames,
// units and the functions its units perform. Sorted and filtered by a proxy in the panel.
#pragma once

#include <QAbstractTableModel>

namespace avatara::editor {

class MotionDocument;

class ClipTableModel final : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Id, Name, Frames, Units, Functions, Source, ColumnCount };
  static constexpr int kClipIdRole = Qt::UserRole + 1;

  explicit ClipTableModel(QObject* parent = nullptr);
  void setDocument(MotionDocument* document);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  // The row showing a clip, or -1.
  int rowOf(long long clip) const;

 private:
  MotionDocument* document_ = nullptr;
};

}  // namespace avatara::editor
