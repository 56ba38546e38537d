// The muscles of the document as a list: every linear muscle of the bound face, both sides,
// with a derived (mirrored) muscle shown in italics and its owner as a tool tip. Updated by
// the document's change signals.
#pragma once

#include <QAbstractListModel>

namespace avatara::editor {

class AvatarDocument;

class MuscleListModel final : public QAbstractListModel {
  Q_OBJECT

 public:
  explicit MuscleListModel(QObject* parent = nullptr);
  void setDocument(AvatarDocument* document);

  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QModelIndex indexOf(const QString& muscle) const;

 private:
  void reload();

  AvatarDocument* document_ = nullptr;
  QStringList names_;
};

}  // namespace avatara::editor
