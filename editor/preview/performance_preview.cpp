#include "editor/preview/performance_preview.h"

#include <QMetaObject>

#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "plugins/espeak/espeak_engine.h"
#include "plugins/opencc/opencc_scripts.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/player/performance_player.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::editor {

PerformancePreview::PerformancePreview(QObject* parent) : QObject(parent) {}

PerformancePreview::~PerformancePreview() {
  if (worker_.joinable()) worker_.join();
  player_.reset();  // before the library it spliced from
}

void PerformancePreview::reset() {
  if (worker_.joinable()) worker_.join();
  ++generation_;  // a result still queued is dropped
  busy_ = false;
  player_.reset();
  library_.reset();
  database_.reset();
  audio_.reset();
  face_.reset();
  pendingFace_.reset();
  avatar_ = nullptr;
}

const pipeline::Schedule* PerformancePreview::schedule() const { return player_ ? &player_->schedule() : nullptr; }

void PerformancePreview::start(const model::Avatar& avatar, const face::FaceModel& face, const pipeline::ScheduleRequest& request) {
  if (worker_.joinable()) worker_.join();  // a job already under way is at most a sentence long
  avatar_ = &avatar;
  pendingFace_ = std::make_unique<face::FaceModel>(face);
  busy_ = true;
  const int generation = ++generation_;
  worker_ = std::thread([this, generation, &avatar, request] {
    // The TTS engine lives and dies on this thread: espeak-ng is not to be shared.
    Result<pipeline::Job> job = [&]() -> Result<pipeline::Job> {
      AVATARA_TRY(engine, plugins::EspeakEngine::create());
      pipeline::ScheduleRequest withScripts = request;
      if (!withScripts.chineseScripts)
        if (auto scripts = plugins::OpenccScripts::create()) withScripts.chineseScripts = *scripts;
      AVATARA_TRY(scheduler, pipeline::Scheduler::create(avatar, *engine, withScripts));
      AVATARA_CHECK(scheduler->submit());
      return scheduler->wait();
    }();
    QMetaObject::invokeMethod(
        this, [this, generation, job = std::move(job)]() mutable { deliver(generation, std::move(job)); }, Qt::QueuedConnection);
  });
}

void PerformancePreview::deliver(int generation, Result<pipeline::Job> job) {
  if (generation != generation_) return;  // superseded by a later start()
  if (worker_.joinable()) worker_.join();
  busy_ = false;
  if (!job) {
    emit failed(QString::fromStdString(job.error().message));
    return;
  }
  warnings_ = job->warnings;
  audio_ = job->audio;
  face_ = std::move(pendingFace_);
  player_.reset();
  player_ = std::make_unique<player::PerformancePlayer>(*avatar_, face_.get(), *job->schedule,
                                                        player::PerformanceOptions{job->audio ? job->audio->duration() : 0.0});
  if (!motionDb_.empty()) {
    // Spliced as `avatara say --motion-db` splices: the database opened afresh each time, so
    // units annotated since the last sentence are used.
    library_.reset();
    database_.reset();
    auto opened = motiondb::Database::open(motionDb_);
    if (!opened) {
      warnings_.insert(warnings_.begin(), opened.error().message);
    } else {
      database_ = std::make_unique<motiondb::Database>(std::move(opened).value());
      auto library = motiondb::DatabaseUnitLibrary::load(*database_);
      if (!library) {
        warnings_.insert(warnings_.begin(), library.error().message);
      } else {
        library_ = std::move(library).value();
        auto realised = player_->realiseGestures(*library_);
        if (!realised) warnings_.insert(warnings_.begin(), realised.error().message);
        else
          for (const std::string& function : (*realised)->skipped)
            warnings_.push_back(motionDb_.filename().string() + " has no unit for '" + function + "'; that gesture is left out");
      }
    }
  }
  emit finished();
}

}  // namespace avatara::editor
