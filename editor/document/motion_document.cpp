#include "editor/document/motion_document.h"

#include <algorithm>

#include <QTimer>
#include <QUndoStack>

#include "editor/commands/clip_edit_command.h"

namespace avatara::editor {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

constexpr int kPollMilliseconds = 500;

}  // namespace

std::unique_ptr<MotionDocument> MotionDocument::open(const QString& file, QString* error) {
  auto db = motiondb::Database::open(file.toStdString());
  if (!db) {
    if (error) *error = q(db.error().message);
    return nullptr;
  }
  std::unique_ptr<MotionDocument> document(new MotionDocument(std::make_unique<motiondb::Database>(std::move(*db))));
  auto report = document->db_->check();
  if (!report) document->readOnly_ = q(report.error().message);
  else if (document->db_->readOnly() && report->problems.empty())
    document->readOnly_ = tr("%1 can only be read here (a package's database, a read-only file or folder); it is open read-only")
                              .arg(file);
  else if (!report->problems.empty())
    document->readOnly_ = tr("the database fails its check (%1%2); it is open read-only")
                              .arg(q(report->problems.front()))
                              .arg(report->problems.size() > 1 ? tr(", and %1 more").arg(report->problems.size() - 1) : QString());
  document->reload();
  return document;
}

MotionDocument::MotionDocument(std::unique_ptr<motiondb::Database> db)
    : db_(std::move(db)), undo_(new QUndoStack(this)), poll_(new QTimer(this)) {
  if (auto version = db_->connection().dataVersion()) dataVersion_ = *version;
  poll_->setInterval(kPollMilliseconds);
  connect(poll_, &QTimer::timeout, this, &MotionDocument::checkForOutsideChanges);
  poll_->start();
}

MotionDocument::~MotionDocument() = default;

QString MotionDocument::fileName() const { return q(db_->file().string()); }

const motiondb::ClipRow* MotionDocument::clip(long long id) const {
  auto it = std::find_if(clips_.begin(), clips_.end(), [&](const auto& c) { return c.id == id; });
  return it == clips_.end() ? nullptr : &*it;
}

const motiondb::ClipUnits* MotionDocument::units(long long clip) const {
  auto it = units_.find(clip);
  return it == units_.end() ? nullptr : &it->second;
}

bool MotionDocument::isFunction(const QString& name) const {
  const std::string n = name.toStdString();
  return std::any_of(functions_.begin(), functions_.end(), [&](const auto& f) { return f.name == n; });
}

void MotionDocument::reload() {
  if (auto clips = db_->clips()) clips_ = std::move(*clips);
  readFunctions();
  std::map<long long, motiondb::ClipUnits> units;
  for (const auto& c : clips_)
    if (auto u = db_->clipUnits(c.id)) units.emplace(c.id, std::move(*u));
  std::vector<long long> changed;
  for (const auto& [id, u] : units)
    if (auto it = units_.find(id); it == units_.end() || !(it->second == u)) changed.push_back(id);
  units_ = std::move(units);
  if (auto version = db_->connection().dataVersion()) dataVersion_ = *version;
  emit clipsChanged();
  for (long long id : changed) emit unitsChanged(id);
}

// The taxonomy counts the units of each function, so it is read again after an edit.
void MotionDocument::readFunctions() {
  if (auto functions = db_->functions()) functions_ = std::move(*functions);
}

void MotionDocument::readUnits(long long clip) {
  if (auto u = db_->clipUnits(clip)) units_[clip] = std::move(*u);
  readFunctions();
  emit unitsChanged(clip);
}

void MotionDocument::checkForOutsideChanges() {
  auto version = db_->connection().dataVersion();
  if (!version || *version == dataVersion_) return;
  reload();
  emit changedOutside();
}

bool MotionDocument::edit(const QString& text, long long clip, const std::function<Status()>& edit, QString* message) {
  const auto fail = [&](const QString& why) {
    if (message) *message = why;
    emit refused(why);
    return false;
  };
  if (!readOnly_.isEmpty()) return fail(readOnly_);
  const motiondb::ClipUnits* seen = units(clip);
  if (!seen) return fail(tr("no clip %1 in %2").arg(clip).arg(fileName()));
  auto done = db_->editClip(clip, edit, seen);
  if (!done) {
    // A stale view is the likeliest cause; show the database as it is.
    checkForOutsideChanges();
    return fail(q(done.error().message));
  }
  units_[clip] = done->after;
  readFunctions();
  undo_->push(new ClipEditCommand(this, text, std::move(*done)));
  emit unitsChanged(clip);
  return true;
}

bool MotionDocument::replace(const QString& text, long long clip, const motiondb::ClipUnits& next, QString* message) {
  return edit(text, clip, [&] { return db_->replaceClipUnits(*units(clip), next); }, message);
}

bool MotionDocument::restore(const motiondb::ClipUnits& expected, const motiondb::ClipUnits& next) {
  if (!readOnly_.isEmpty()) {
    emit refused(readOnly_);
    return false;
  }
  checkForOutsideChanges();
  if (auto done = db_->replaceClipUnits(expected, next); !done) {
    emit refused(q(done.error().message));
    return false;
  }
  readUnits(next.clip);
  return true;
}

}  // namespace avatara::editor
