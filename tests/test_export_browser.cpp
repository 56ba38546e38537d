// The exported avatar as a web visitor sees it: three.js in Debian's Chromium loads the .glb,
// sets morph targets by name, and its pictures are compared with Avatara's own render of the same
// pose from the same camera — the silhouettes must agree (IoU ≥ 0.95), and where the mouth
// changes from the neutral face it must change in the same place; a spoken sentence exported as
// the file's animation plays in three.js as in Avatara.
#include <QtTest>

#include <cmath>
#include <numeric>

#include "plugins/espeak/espeak_engine.h"
#include "plugins/gltf/gltf_export.h"
#include "plugins/gltf/morph_targets.h"
#include "plugins/gltf/performance_animation.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/offscreen_renderer.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/pipeline/scheduler.h"
#include "runtime/player/performance_player.h"
#include "test_support.h"
#include "web_support.h"

using namespace avatara;

namespace {

constexpr int kSize = 480;
// A background no skin, cloth or eye has, so a silhouette is every pixel far from it.
const glm::vec3 kBackground(1.0f, 0.0f, 1.0f);

struct Mask {
  std::vector<bool> on;
  int count() const { return int(std::count(on.begin(), on.end(), true)); }
};

glm::vec3 rgbAt(const QImage& image, int x, int y) {
  const QRgb p = image.pixel(x, y);
  return glm::vec3(qRed(p), qGreen(p), qBlue(p)) / 255.0f;
}

QImage toQImage(const render::Image& image) {
  return QImage(image.rgba.data(), image.width, image.height, QImage::Format_RGBA8888).copy();
}

Mask silhouette(const QImage& image) {
  Mask m{std::vector<bool>(std::size_t(image.width() * image.height()))};
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) m.on[std::size_t(y * image.width() + x)] = glm::distance(rgbAt(image, x, y), kBackground) > 0.35f;
  return m;
}

float brightness(const QImage& image, int x, int y) { return glm::dot(rgbAt(image, x, y), glm::vec3(0.3f, 0.59f, 0.11f)); }

// How alike two pictures' changes from their neutral pictures are inside `box`: the correlation
// of the brightness differences, pixel by pixel. The two renderers light differently, so their
// brightness is compared in how it changes, not in its value; a target that moves the lips
// elsewhere, or not at all, correlates poorly.
double changeCorrelation(const QImage& a, const QImage& aNeutral, const QImage& b, const QImage& bNeutral, const QRect& box,
                         double* aChange) {
  std::vector<double> da, db;
  for (int y = box.top(); y <= box.bottom(); ++y)
    for (int x = box.left(); x <= box.right(); ++x) {
      da.push_back(brightness(a, x, y) - brightness(aNeutral, x, y));
      db.push_back(brightness(b, x, y) - brightness(bNeutral, x, y));
    }
  const auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); };
  const double ma = mean(da), mb = mean(db);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < da.size(); ++i) sab += (da[i] - ma) * (db[i] - mb), saa += (da[i] - ma) * (da[i] - ma), sbb += (db[i] - mb) * (db[i] - mb);
  *aChange = std::sqrt(saa / double(da.size()));
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

double iou(const Mask& a, const Mask& b) {
  int both = 0, either = 0;
  for (std::size_t i = 0; i < a.on.size(); ++i) both += a.on[i] && b.on[i], either += a.on[i] || b.on[i];
  return either ? double(both) / double(either) : 1.0;
}

QJsonArray vec(glm::vec3 v) { return QJsonArray{v.x, v.y, v.z}; }

// Renders `shots` of the file in three.js in Chromium from `camera` (tests/web/screenshot.mjs);
// returns what it printed, or fails the test.
QJsonObject shootInBrowser(const QString& dir, const QString& glb, const render::Camera& camera, const QJsonArray& shots) {
  const QJsonObject job{{"file", glb}, {"width", kSize}, {"height", kSize}, {"background", vec(kBackground)},
                        {"camera", QJsonObject{{"eye", vec(camera.eye)}, {"target", vec(camera.target)}, {"fov", camera.verticalFovDegrees},
                                               {"near", camera.nearPlane}, {"far", camera.farPlane}}},
                        {"shots", shots}};
  const QJsonObject result = test::renderInBrowser(dir, job);
  // AVATARA_KEEP_PICTURES=DIR keeps both renders of every shot, to look at.
  if (qEnvironmentVariableIsSet("AVATARA_KEEP_PICTURES")) {
    const QString keep = qEnvironmentVariable("AVATARA_KEEP_PICTURES");
    QDir().mkpath(keep);
    for (const QString& f : QDir(dir).entryList({"*.png"})) QFile::copy(dir + "/" + f, keep + "/" + f);
  }
  return result;
}

// The mouth's box on screen: around the corners, from the nose tip down past the chin.
QRect mouthBox(const model::Avatar& avatar, const render::Camera& camera) {
  const glm::mat4 toClip = camera.projection(1.0f) * camera.view();
  const auto pixel = [&](const std::string& landmark) {
    const glm::vec4 clip = toClip * glm::vec4(avatar.findLandmark(landmark)->position, 1.0f);
    return QPoint(int((clip.x / clip.w * 0.5f + 0.5f) * kSize), int((0.5f - clip.y / clip.w * 0.5f) * kSize));
  };
  const QPoint left = pixel("mouth_corner_left"), right = pixel("mouth_corner_right"), nose = pixel("nose_tip"), chin = pixel("chin");
  const int margin = (left.x() - right.x()) / 3;
  return QRect(QPoint(std::min(left.x(), right.x()) - margin, nose.y()), QPoint(std::max(left.x(), right.x()) + margin, chin.y() + 2 * margin));
}

QImage drawFrame(render::OffscreenRenderer& renderer, const model::AvatarFrame& frame, const render::Camera& camera) {
  renderer.upload(frame);
  render::DrawOptions draw;
  draw.background = kBackground;
  if (!renderer.drawUploaded(camera, draw).ok()) return {};
  return toQImage(renderer.readImage()).convertToFormat(QImage::Format_RGB32);
}

}  // namespace

class TestExportBrowser : public QObject {
  Q_OBJECT

 private slots:
  void threeJsShowsWhatAvataraShows() {
    QVERIFY2(QFileInfo::exists(test::webFolder() + "/node_modules/puppeteer-core"), "puppeteer-core is missing: scripts/setup.sh installs it");
    QVERIFY2(QFileInfo::exists("/usr/bin/chromium"), "chromium is missing: scripts/setup.sh installs it");
    render::GuiSession gui;
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY(avatar.ok());
    auto face = face::loadFaceModel(*avatar);
    QVERIFY(face.ok());
    QTemporaryDir dir;
    const std::string glb = dir.filePath("sample.glb").toStdString();
    QVERIFY(gltf::writeGlb(*avatar, &*face, glb).ok());

    render::RenderOptions options;
    options.width = options.height = kSize;
    auto renderer = render::OffscreenRenderer::create(options);
    QVERIFY2(renderer.ok(), renderer.ok() ? "" : renderer.error().message.c_str());
    QVERIFY((*renderer)->load(*avatar).ok());
    const render::Camera camera = render::frameAvatar(*avatar, render::CameraPreset::Face, 1.0f);

    // Each shot: the targets three.js sets, and the recipe Avatara poses for the same thing.
    const std::vector<gltf::TargetRecipe> recipes = gltf::targetRecipes(*face);
    const auto recipe = [&](const std::string& name) {
      return *std::find_if(recipes.begin(), recipes.end(), [&](const gltf::TargetRecipe& r) { return r.name == name; });
    };
    const QStringList shots = {"neutral", "viseme_PP", "jawOpen", "mouthSmileLeft", "viseme_aa"};
    QJsonArray jobShots;
    std::vector<QImage> ours;
    model::AvatarFrame frame = model::restFrame(*avatar);
    for (const QString& shot : shots) {
      const QString out = dir.filePath(shot + "-three.png");
      QJsonObject weights;
      if (shot != "neutral") weights[shot] = 1.0;
      jobShots.append(QJsonObject{{"out", out}, {"weights", weights}});
      if (shot == "neutral") model::resetToRest(*avatar, frame);
      else gltf::evaluateRecipe(*avatar, *face, recipe(shot.toStdString()), frame);
      ours.push_back(drawFrame(**renderer, frame, camera));
      QVERIFY(!ours.back().isNull());
      ours.back().save(dir.filePath(shot + "-avatara.png"));
    }
    const QJsonObject result = shootInBrowser(dir.path(), QString::fromStdString(glb), camera, jobShots);
    QVERIFY2(!result.contains("failure"), qPrintable(result["failure"].toString()));
    QCOMPARE(result["targets"].toInt(), int(recipes.size()));
    for (const QJsonValue& s : result["shots"].toArray()) QVERIFY2(s.toObject()["missing"].toArray().isEmpty(), "a target name was not found");
    const QRect mouth = mouthBox(*avatar, camera);

    std::vector<QImage> three;
    for (qsizetype i = 0; i < shots.size(); ++i) {
      QImage picture(dir.filePath(shots[i] + "-three.png"));
      QVERIFY(!picture.isNull() && picture.width() == kSize);
      three.push_back(picture.convertToFormat(QImage::Format_RGB32));
      const double silhouettes = iou(silhouette(three.back()), silhouette(ours[std::size_t(i)]));
      qInfo("%s: silhouette IoU %.4f", qPrintable(shots[i]), silhouettes);
      QVERIFY2(silhouettes >= 0.95, qPrintable(shots[i] + QString(": silhouette IoU %1").arg(silhouettes)));
    }
    for (qsizetype i = 1; i < shots.size(); ++i) {
      double change = 0.0;
      const double r = changeCorrelation(ours[std::size_t(i)], ours[0], three[std::size_t(i)], three[0], mouth, &change);
      qInfo("%s: the mouth's change from neutral correlates %.3f between Avatara and three.js (Avatara's change %.3f)",
            qPrintable(shots[i]), r, change);
      QVERIFY2(change > 0.01, qPrintable(shots[i] + " does not change Avatara's mouth"));
      QVERIFY2(r >= 0.7, qPrintable(shots[i] + QString(": three.js changes the mouth unlike Avatara (correlation %1)").arg(r)));
      // And more like Avatara's picture of the same target than like its picture of any other.
      for (qsizetype j = 1; j < shots.size(); ++j) {
        if (j == i) continue;
        const double other = changeCorrelation(ours[std::size_t(j)], ours[0], three[std::size_t(i)], three[0], mouth, &change);
        QVERIFY2(other < r, qPrintable(QString("three.js's %1 looks more like Avatara's %2 (%3) than its %1 (%4)").arg(shots[i], shots[j]).arg(other).arg(r)));
      }
    }
  }

  // A sentence exported as the file's animation and played by three.js's AnimationMixer: at
  // moments of the speech its picture is Avatara's own picture of the same moment.
  void aSpokenSentencePlaysInThreeJsAsInAvatara() {
    render::GuiSession gui;
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY(avatar.ok());
    auto face = face::loadFaceModel(*avatar);
    QVERIFY(face.ok());
    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine.ok());
    pipeline::ScheduleRequest request;
    request.text = "Good morning, what would you like to know?";
    auto scheduler = pipeline::Scheduler::create(*avatar, **engine, request);
    QVERIFY(scheduler.ok());
    auto job = (*scheduler)->wait();
    QVERIFY(job.ok());
    player::PerformancePlayer performance(*avatar, &*face, *job->schedule, {.audioDuration = job->audio->duration()});
    const gltf::BakedTargets baked = gltf::bakeTargets(*avatar, *face);
    const gltf::SampledPerformance sampled = gltf::samplePerformance(*avatar, performance, &*face, baked, 30.0);
    QTemporaryDir dir;
    const QString glb = dir.filePath("sentence.glb");
    QVERIFY(gltf::writeGlb(*avatar, &*face, glb.toStdString(), {.progress = {}, .targets = &baked, .animation = &sampled}).ok());

    auto renderer = render::OffscreenRenderer::create({kSize, kSize, 4});
    QVERIFY(renderer.ok());
    QVERIFY((*renderer)->load(*avatar).ok());
    const render::Camera camera = render::frameAvatar(*avatar, render::CameraPreset::Face, 1.0f);
    // The neutral face first (the mixer then holds the pose it last played), then the frames
    // where the jaw is open widest in each third of the speech.
    model::AvatarFrame frame = model::restFrame(*avatar);
    std::vector<QImage> ours = {drawFrame(**renderer, frame, camera)};
    QJsonArray shots = {QJsonObject{{"out", dir.filePath("neutral-three.png")}}};
    const std::size_t jaw = *face->rig.channel("jaw");
    const std::size_t frames = sampled.times.size();
    for (int third = 0; third < 3; ++third) {
      std::size_t widest = third * frames / 3;
      for (std::size_t f = third * frames / 3; f < (third + 1) * frames / 3; ++f)
        if (sampled.poses[f].values[jaw] > sampled.poses[widest].values[jaw]) widest = f;
      performance.evaluate(performance.timeOfFrame(widest, sampled.fps), frame);
      ours.push_back(drawFrame(**renderer, frame, camera));
      ours.back().save(dir.filePath(QString("frame%1-avatara.png").arg(widest)));
      shots.append(QJsonObject{{"out", dir.filePath(QString("frame%1-three.png").arg(widest))}, {"time", double(sampled.times[widest])}});
    }
    const QJsonObject result = shootInBrowser(dir.path(), glb, camera, shots);
    QVERIFY2(!result.contains("failure"), qPrintable(result["failure"].toString()));
    QCOMPARE(result["animations"].toArray().size(), qsizetype(1));
    const QRect mouth = mouthBox(*avatar, camera);
    std::vector<QImage> three;
    for (const QJsonValue& shot : shots) three.push_back(QImage(shot.toObject()["out"].toString()).convertToFormat(QImage::Format_RGB32));
    for (std::size_t i = 1; i < ours.size(); ++i) {
      const double silhouettes = iou(silhouette(three[i]), silhouette(ours[i]));
      double change = 0.0;
      const double r = changeCorrelation(ours[i], ours[0], three[i], three[0], mouth, &change);
      qInfo("%s: silhouette IoU %.4f, the mouth's change from neutral correlates %.3f (Avatara's change %.3f)",
            qPrintable(shots[qsizetype(i)].toObject()["out"].toString().section('/', -1)), silhouettes, r, change);
      QVERIFY2(silhouettes >= 0.95, qPrintable(QString("silhouette IoU %1").arg(silhouettes)));
      QVERIFY2(change > 0.01, "the speech does not open Avatara's mouth");
      QVERIFY2(r >= 0.7, qPrintable(QString("three.js's mouth moves unlike Avatara's (correlation %1)").arg(r)));
    }
  }
};

QTEST_MAIN(TestExportBrowser)
#include "test_export_browser.moc"
