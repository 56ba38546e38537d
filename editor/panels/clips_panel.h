// The Clips dock: the unit database beside the avatar — open or create one, import captured
// and authored clips (in the background, with a progress dialog whose Cancel leaves the
// database as it was), exchange a clip's annotations with ELAN — and its clip browser (filter
// by any column) over the units table of the chosen clip.
#pragma once

#include <QStringList>
#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace avatara::editor {

class AvatarDocument;
class ClipTableModel;
class MotionDocument;
class UnitTableModel;

class ClipsPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit ClipsPanel(QWidget* parent = nullptr);
  void setDocument(MotionDocument* document);
  void setAvatarDocument(AvatarDocument* document) { avatar_ = document; }

  // Imports files into the open database in one transaction on a worker thread, showing
  // progress; false when cancelled or refused (the database then is as it was).
  bool importFiles(const QStringList& files);
  bool exportEaf(const QString& file);
  bool importEaf(const QString& file);

  void chooseClip(long long clip);
  long long currentClip() const { return clip_; }
  void selectUnit(long long unit);

  ClipTableModel* clipModel() const { return clips_; }
  UnitTableModel* unitModel() const { return units_; }
  QTableView* clipView() const { return clipView_; }
  // The last problem shown (a refused edit, a file that would not import), or empty.
  QString message() const;
  QTableView* unitView() const { return unitView_; }
  QLineEdit* filter() const { return filter_; }

 signals:
  void openRequested();
  void createRequested();
  void clipChosen(long long clip);
  void unitChosen(long long unit);
  void problem(const QString& message);

 private:
  void updateState();
  void showChosenClip();
  void report(const QString& message);

  MotionDocument* document_ = nullptr;
  AvatarDocument* avatar_ = nullptr;
  long long clip_ = 0;
  QLabel* file_;
  QLabel* message_;
  QLineEdit* filter_;
  QPushButton* import_;
  QPushButton* exportEaf_;
  QPushButton* importEaf_;
  ClipTableModel* clips_;
  QSortFilterProxyModel* proxy_;
  UnitTableModel* units_;
  QTableView* clipView_;
  QTableView* unitView_;
};

}  // namespace avatara::editor
