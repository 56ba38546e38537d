// A long write to a unit database — an import of clips, a graph build — on a worker thread with
// a connection of its own, the whole of it one transaction, behind a window-modal progress
// dialog. Cancel (which the work asks about between its steps), an error or a crash leaves the
// database as it was; the window keeps painting meanwhile. The open MotionDocument sees the
// commit as any other program's.
#pragma once

#include <functional>
#include <string>

#include <QString>

#include "runtime/core/result.h"

class QWidget;

namespace avatara::motiondb {
class Database;
}

namespace avatara::editor {

struct BackgroundSteps {
  // From the worker: a step's label (empty: keep the last) and a value out of the maximum.
  std::function<void(const QString& label, int value)> report;
  std::function<bool()> cancelled;
};

struct BackgroundOutcome {
  bool cancelled = false;
  std::string error;  // empty when the work committed (or was cancelled)
  bool committed() const { return !cancelled && error.empty(); }
};

BackgroundOutcome writeInBackground(QWidget* parent, const QString& file, const QString& title, const QString& dialogName,
                                    int maximum,
                                    const std::function<Status(motiondb::Database& db, const BackgroundSteps& steps)>& work);

}  // namespace avatara::editor
