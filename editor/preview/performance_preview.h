// A sentence or script performed by the document's avatar, for the editor's preview: the
// runtime's pipeline (the same Scheduler as `avatara say`, with espeak-ng) runs on a worker
// thread, so the window never waits for it, and the finished schedule is played by the
// runtime's PerformancePlayer. The preview plays a copy of the face as it was when the
// sentence was spoken: edits made while it plays do not pull the rig from under it.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include <QObject>
#include <QString>

#include "runtime/face/face_model.h"
#include "runtime/pipeline/scheduler.h"

namespace avatara::player {
class PerformancePlayer;
}
namespace avatara::speech {
struct Speech;
}
namespace avatara::motiondb {
class Database;
class DatabaseUnitLibrary;
}

namespace avatara::editor {

class PerformancePreview final : public QObject {
  Q_OBJECT

 public:
  explicit PerformancePreview(QObject* parent = nullptr);
  ~PerformancePreview() override;

  // Starts scheduling `request` for `avatar` (which must outlive the preview); a preview
  // already running is let finish and its result dropped.
  void start(const model::Avatar& avatar, const face::FaceModel& face, const pipeline::ScheduleRequest& request);
  // The unit database the performances' gestures are spliced from (as `avatara say
  // --motion-db` does); empty: none, the gestures stay on the timeline only.
  void setMotionDatabase(const std::filesystem::path& file) { motionDb_ = file; }
  const std::filesystem::path& motionDatabase() const { return motionDb_; }
  bool busy() const { return busy_; }
  // Forgets the performance, waiting for a job under way to end: before its avatar goes.
  void reset();

  // The last finished performance, or null.
  player::PerformancePlayer* player() const { return player_.get(); }
  const pipeline::Schedule* schedule() const;
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The last finished performance's speech, or null.
  const speech::Speech* audio() const { return audio_.get(); }

 signals:
  void finished();
  void failed(const QString& message);

 private:
  void deliver(int generation, Result<pipeline::Job> job);

  const model::Avatar* avatar_ = nullptr;
  std::unique_ptr<face::FaceModel> face_;         // the face the player plays
  std::unique_ptr<face::FaceModel> pendingFace_;  // the face of the job under way
  std::filesystem::path motionDb_;
  std::unique_ptr<motiondb::Database> database_;  // the library reads its clips through it
  std::unique_ptr<motiondb::DatabaseUnitLibrary> library_;
  std::unique_ptr<player::PerformancePlayer> player_;
  std::vector<std::string> warnings_;
  std::shared_ptr<speech::Speech> audio_;
  std::thread worker_;
  int generation_ = 0;
  bool busy_ = false;
};

}  // namespace avatara::editor
