// The product's central path, as a program that links only the libraries would run it (no
// `avatara` command): a motion database made from the sample's keyed gestures, a script through
// the pipeline with the real TTS, gestures spliced onto the body with their strokes on their
// words, every frame rendered offscreen and streamed into an mp4 with the speech.
#include <QtTest>

#include <cmath>

#include "media_support.h"
#include "motiondb/clip_import.h"
#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "plugins/assimp/assimp_clip_importer.h"
#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_video.h"
#include "render/frame_recorder.h"
#include "render/frame_sink.h"
#include "render/offscreen_renderer.h"
#include "runtime/body/rig.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/player/performance_player.h"
#include "test_support.h"

using namespace avatara;

namespace {

// Passes frames on to a video and keeps the ones asked for.
class KeepingSink final : public render::FrameSink {
 public:
  KeepingSink(render::FrameSink& video, std::vector<std::size_t> keep) : video_(video), keep_(std::move(keep)) {}
  Status write(const render::Image& frame) override {
    if (std::find(keep_.begin(), keep_.end(), next_++) != keep_.end()) kept.push_back(frame);
    return video_.write(frame);
  }
  Status finish() override { return video_.finish(); }
  std::vector<render::Image> kept;

 private:
  render::FrameSink& video_;
  std::vector<std::size_t> keep_;
  std::size_t next_ = 0;
};

// Pixels that differ clearly between two pictures of the same size.
std::size_t changedPixels(const render::Image& a, const render::Image& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    n += std::abs(int(a.rgba[i]) - int(b.rgba[i])) + std::abs(int(a.rgba[i + 1]) - int(b.rgba[i + 1])) > 60;
  return n;
}

}  // namespace

class TestPerformance : public QObject {
  Q_OBJECT

 private slots:
  void aScriptWithGesturesBecomesAVideo() {
    QTemporaryDir dir;
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    auto face = face::loadFaceModel(*avatar);
    QVERIFY(face.ok());

    // The unit database: rest, a wave and an offer, with the transitions between them.
    auto db = motiondb::Database::create(dir.filePath("gestures.db").toStdString(), "makehuman", avatar->rig()->skeleton,
                                         avatar->jointMaps());
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().message.c_str());
    const io::ClipImporters importers = plugins::clipImporters();
    for (const char* name : {"rest.xml", "wave.xml", "offer.xml"}) {
      auto clip = motiondb::clipFromFile(*db, test::sourcePath(std::string("samples/motions/") + name), importers);
      QVERIFY2(clip.ok(), clip.ok() ? "" : clip.error().message.c_str());
      QVERIFY(db->importClip(*clip).ok());
    }
    QVERIFY(db->buildGraph({}).ok());
    auto library = motiondb::DatabaseUnitLibrary::load(*db);
    QVERIFY(library.ok());

    // The script through the pipeline.
    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine.ok());
    const QString script = dir.filePath("script.xml");
    QFile file(script);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("<script version=\"1\"><sentence><gesture function=\"greeting\">Hello</gesture> there, please take "
               "<gesture function=\"offer\">this</gesture> form.</sentence></script>");
    file.close();
    pipeline::ScheduleRequest request;
    request.script = script.toStdString();
    request.framesPerSecond = 15;
    auto scheduler = pipeline::Scheduler::create(*avatar, **engine, request);
    QVERIFY(scheduler.ok());
    auto job = (*scheduler)->wait();
    QVERIFY2(job.ok(), job.ok() ? "" : job.error().message.c_str());

    // Played with its gestures: each stroke on its word.
    player::PerformancePlayer performance(*avatar, &*face, *job->schedule, {job->audio->duration()});
    auto body = performance.realiseGestures(**library);
    QVERIFY2(body.ok(), body.ok() ? "" : body.error().message.c_str());
    QCOMPARE((*body)->splice.units.size(), std::size_t(2));
    const auto wordStart = [&](const std::string& text) {
      for (const auto& w : job->schedule->words)
        if (w.text == text) return w.start;
      return -1.0;
    };
    const double hello = wordStart("Hello"), take = wordStart("this");
    const double lead = performance.lead();
    QVERIFY(std::abs((*body)->splice.units[0].stroke - lead - hello) < 1.0 / 30.0);
    QVERIFY(std::abs((*body)->splice.units[1].stroke - lead - take) < 1.0 / 30.0);

    // Recorded: the first frame, and the frame of the wave's stroke, kept to look at.
    render::GuiSession gui;
    auto renderer = render::OffscreenRenderer::create({160, 200, 4});
    QVERIFY2(renderer.ok(), renderer.ok() ? "" : renderer.error().message.c_str());
    QVERIFY((*renderer)->load(*avatar).ok());
    const double fps = request.framesPerSecond;
    const render::Timeline timeline{performance.begin(), fps, performance.frameCount(fps)};
    const std::size_t strokeFrame = std::size_t(std::lround((hello - performance.begin()) * fps));
    const QString out = dir.filePath("performance.mp4");
    auto video = plugins::openVideo(out.toStdString(), {fps, job->audio.get(), lead, double(timeline.frames) / fps});
    QVERIFY2(video.ok(), video.ok() ? "" : video.error().message.c_str());
    KeepingSink sink(**video, {0, strokeFrame});
    model::AvatarFrame frame = model::restFrame(*avatar);
    const render::Camera camera = render::frameAvatar(*avatar, render::CameraPreset::Body, 160.0f / 200.0f);
    auto recorded = render::recordFrames(**renderer, camera, render::videoDrawOptions(), timeline, [&](double t, model::AvatarFrame& f) { performance.evaluate(t, f); },
                                         frame, sink);
    QVERIFY2(recorded.ok(), recorded.ok() ? "" : recorded.error().message.c_str());

    const test::Media media = test::probeMedia(out);
    QCOMPARE(media.videoFrames, int(timeline.frames));
    QVERIFY2(std::abs(media.audioDuration - media.videoDuration) < 0.05,
             qPrintable(QString("picture %1 s, sound %2 s").arg(media.videoDuration).arg(media.audioDuration)));
    QCOMPARE(sink.kept.size(), std::size_t(2));
    // The raised arm shows: a part of the picture changed between rest and the wave's stroke.
    const std::size_t changed = changedPixels(sink.kept[0], sink.kept[1]);
    QVERIFY2(changed > 160 * 200 / 100, qPrintable(QString("%1 pixels changed for the wave").arg(changed)));
  }
};

QTEST_APPLESS_MAIN(TestPerformance)
#include "test_performance.moc"
