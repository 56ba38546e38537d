#include "editor/document/background_write.h"

#include <atomic>
#include <memory>
#include <thread>

#include <QEventLoop>
#include <QPointer>
#include <QProgressDialog>

#include "motiondb/database.h"

namespace avatara::editor {

BackgroundOutcome writeInBackground(QWidget* parent, const QString& file, const QString& title, const QString& dialogName,
                                    int maximum,
                                    const std::function<Status(motiondb::Database& db, const BackgroundSteps& steps)>& work) {
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  QProgressDialog progress(title, QObject::tr("Cancel"), 0, maximum, parent);
  progress.setObjectName(dialogName);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(300);
  QObject::connect(&progress, &QProgressDialog::canceled, [cancel] { *cancel = true; });
  QPointer<QProgressDialog> dialog(&progress);
  QEventLoop loop;
  // The worker's reports and its end reach the dialog through the loop, on this thread.
  const auto post = [&loop](auto f) { QMetaObject::invokeMethod(&loop, std::move(f), Qt::QueuedConnection); };
  const BackgroundSteps steps{[&](const QString& label, int value) {
                                post([dialog, label, value] {
                                  if (!dialog) return;
                                  if (!label.isEmpty()) dialog->setLabelText(label);
                                  dialog->setValue(value);
                                });
                              },
                              [cancel] { return bool(*cancel); }};
  std::string error;
  std::thread worker([&] {
    const Status done = [&]() -> Status {
      AVATARA_TRY(db, motiondb::Database::open(file.toStdString()));
      AVATARA_TRY(tx, motiondb::Transaction::begin(db.connection()));
      AVATARA_CHECK(work(db, steps));
      if (!*cancel) AVATARA_CHECK(tx.commit());
      return success();  // cancelled: the transaction rolls back as it goes
    }();
    if (!done) error = done.error().message;
    post([&loop] { loop.quit(); });
  });
  loop.exec();
  worker.join();
  progress.reset();
  return {bool(*cancel) && error.empty(), error};
}

}  // namespace avatara::editor
