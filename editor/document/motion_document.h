// A unit database open in the editor, beside the avatar (issue 12): its clips and the units
// they are cut into, for the clip browser, the units table and the annotation timeline.
//
// Every edit is one SQLite transaction and one undo command whose undo is a transaction too:
// an edit is run through Database::editClip, which returns the clip's units before and after;
// undo and redo put one back in place of the other with Database::replaceClipUnits, provided
// the clip is still as the command left it. Nothing is kept unsaved, so there is no autosave.
//
// Other programs may write the same file (a second editor, `avatara db annotate` in a shell).
// The document polls SQLite's data_version and re-reads what changed; an edit or an undo
// acting on a view older than the file is refused with a message and the view refreshed —
// never merged blindly. A database that fails `check` opens read-only, the reason shown.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>

#include "motiondb/database.h"

class QTimer;
class QUndoStack;

namespace avatara::editor {

class MotionDocument final : public QObject {
  Q_OBJECT

 public:
  // Null with `error` set when the file cannot be opened as a motion database.
  static std::unique_ptr<MotionDocument> open(const QString& file, QString* error);
  ~MotionDocument() override;

  motiondb::Database& database() { return *db_; }
  const motiondb::Database& database() const { return *db_; }
  QString fileName() const;
  QUndoStack* undoStack() const { return undo_; }
  // Why edits are refused (the integrity check failed), or empty.
  const QString& readOnlyReason() const { return readOnly_; }

  const std::vector<motiondb::ClipRow>& clips() const { return clips_; }
  const motiondb::ClipRow* clip(long long id) const;
  // The clip's units as last read (null for an unknown clip).
  const motiondb::ClipUnits* units(long long clip) const;
  const std::vector<motiondb::FunctionRow>& functions() const { return functions_; }
  bool isFunction(const QString& name) const;

  // Runs `edit` on one clip as one transaction and one undo step named `text`; refused (false,
  // `message` set) when read-only, when the clip changed elsewhere since it was read (the view
  // is refreshed), or when the database refuses the edit itself.
  bool edit(const QString& text, long long clip, const std::function<Status()>& edit, QString* message = nullptr);
  // The clip's units replaced by `next` (made from units(clip) with something changed).
  bool replace(const QString& text, long long clip, const motiondb::ClipUnits& next, QString* message = nullptr);

  // Re-reads clips and units if another program committed since the last look.
  void checkForOutsideChanges();
  // Re-reads everything (after an import by this process, or a refused edit).
  void reload();

  // Undo commands' work: puts `next` in place of `expected`. False (and `refused` emitted)
  // when the clip is no longer `expected`.
  bool restore(const motiondb::ClipUnits& expected, const motiondb::ClipUnits& next);

 signals:
  void clipsChanged();
  void unitsChanged(long long clip);
  // Another program wrote to the database and the document re-read it.
  void changedOutside();
  // An edit, undo or redo that could not be applied, and why.
  void refused(const QString& message);

 private:
  explicit MotionDocument(std::unique_ptr<motiondb::Database> db);
  void readUnits(long long clip);
  void readFunctions();

  std::unique_ptr<motiondb::Database> db_;
  QUndoStack* undo_;
  QTimer* poll_;
  QString readOnly_;
  long long dataVersion_ = 0;
  std::vector<motiondb::ClipRow> clips_;
  std::vector<motiondb::FunctionRow> functions_;
  std::map<long long, motiondb::ClipUnits> units_;
};

}  // namespace avatara::editor
