// Real OpenGL (Mesa under Xvfb): the face view shows a lit, symmetric face with brown eyes,
// the body view fits the whole figure, the renderer draws the evaluated frame, the baked
// occlusion keeps an opened mouth dark inside, cameras frame and orbit, contact sheets lay out
// their cells, and the frame recorder hands every frame to its sink.
#include <QtTest>

#include <QImage>

#include "render/contact_sheet.h"
#include "render/frame_recorder.h"
#include "render/frame_sink.h"
#include "render/offscreen_renderer.h"
#include "render/region_paint.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "test_support.h"

using namespace avatara;

namespace {

constexpr int kSize = 400;

// The renderer's clear colour, 0.23 0.25 0.28, in 8 bits.
bool isBackground(const std::uint8_t* p) {
  return std::abs(p[0] - 59) + std::abs(p[1] - 64) + std::abs(p[2] - 71) < 12;
}

glm::ivec2 project(const render::Camera& camera, const glm::vec3& p, int width, int height) {
  const glm::vec4 clip = camera.projection(float(width) / float(height)) * camera.view() * glm::vec4(p, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {int((ndc.x * 0.5f + 0.5f) * width), int((0.5f - ndc.y * 0.5f) * height)};
}

float luminance(const std::uint8_t* p) { return 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]; }

}  // namespace

class TestRender : public QObject {
  Q_OBJECT

  std::unique_ptr<render::GuiSession> gui_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  model::Avatar avatar_;

  render::Image renderView(render::CameraPreset preset, const model::AvatarFrame& frame, render::Camera* used = nullptr) {
    const render::Camera camera = render::frameAvatar(avatar_, preset, 1.0f);
    if (used) *used = camera;
    auto image = renderer_->render(frame, camera);
    if (!image) qFatal("%s", image.error().message.c_str());
    return std::move(image).value();
  }

 private slots:
  void initTestCase() {
    gui_ = std::make_unique<render::GuiSession>();
    auto avatar = test::loadAvatarFile(test::sampleAvatarPath());
    QVERIFY2(avatar.ok(), avatar.ok() ? "" : avatar.error().message.c_str());
    avatar_ = std::move(avatar).value();
    render::RenderOptions options;
    options.width = options.height = kSize;
    auto renderer = render::OffscreenRenderer::create(options);
    QVERIFY2(renderer.ok(), renderer.ok() ? "" : renderer.error().message.c_str());
    renderer_ = std::move(renderer).value();
    auto loaded = renderer_->load(avatar_);
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().message.c_str());
  }

  void faceViewShowsALitFace() {
    render::Camera camera;
    const render::Image image = renderView(render::CameraPreset::Face, model::restFrame(avatar_), &camera);
    QCOMPARE(image.width, kSize);
    // The nose tip is on skin, and skin is lit warm: red over green over blue.
    const glm::ivec2 nose = project(camera, avatar_.findLandmark("nose_tip")->position, kSize, kSize);
    QVERIFY(nose.x > kSize / 3 && nose.x < 2 * kSize / 3 && nose.y > kSize / 3 && nose.y < 3 * kSize / 4);
    const std::uint8_t* skin = image.pixel(nose.x, nose.y);
    QVERIFY(!isBackground(skin));
    QVERIFY2(skin[0] > skin[1] && skin[1] > skin[2] && luminance(skin) > 90.0f,
             qPrintable(QString("nose pixel %1 %2 %3").arg(skin[0]).arg(skin[1]).arg(skin[2])));
    // The face fills the middle of the picture; the corners are background.
    QVERIFY(!isBackground(image.pixel(kSize / 2, kSize / 2)));
    QVERIFY(isBackground(image.pixel(2, 2)) && isBackground(image.pixel(kSize - 3, 2)));
  }

  void irisesAreBrown() {
    render::Camera camera;
    const render::Image image = renderView(render::CameraPreset::Face, model::restFrame(avatar_), &camera);
    for (float side : {-1.0f, 1.0f}) {
      // The iris is at the front of the eyeball, in line with the eye centre.
      const glm::vec3 centre = avatar_.findLandmark(side > 0 ? "eye_center_left" : "eye_center_right")->position;
      const glm::ivec2 at = project(camera, centre + glm::vec3(0.0f, 0.0f, 0.017f), kSize, kSize);
      // Look in a small window (the pupil is black, the glint white): most pixels there are
      // brown — darker than the skin, with a hue between 15° and 50° (an orange-brown, as human
      // brown eyes are; the file's texture is a maroon near 5° until the sample grades it).
      int brown = 0, total = 0;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx, ++total) {
          const std::uint8_t* p = image.pixel(at.x + dx, at.y + dy);
          const float r = p[0], g = p[1], b = p[2], high = std::max({r, g, b}), low = std::min({r, g, b});
          if (high != r || high - low < 8.0f || luminance(p) >= 110.0f) continue;
          const float hue = 60.0f * (g - b) / (high - low);
          if (hue > 15.0f && hue < 50.0f) ++brown;
        }
      QVERIFY2(brown * 2 > total, qPrintable(QString("eye side %1: %2 of %3 brown").arg(side).arg(brown).arg(total)));
    }
  }

  // A painted eyebrow is drawn from its shape, pixel by pixel: across the brow its upper edge
  // runs smoothly (no column more than a pixel off the line through its neighbours), where
  // painted per vertex it stepped by several pixels from vertex to vertex of the skin.
  void eyebrowsAreDrawnSmoothly() {
    render::Camera camera;
    const render::Image image = renderView(render::CameraPreset::Face, model::restFrame(avatar_), &camera);
    const glm::vec3 eye = avatar_.findLandmark("eye_center_left")->position;
    // From the middle of the brow's run, one column a pixel, scanning down from the forehead to
    // the first pixel much darker than the forehead above it.
    const glm::ivec2 from = project(camera, eye + glm::vec3(-0.008f, 0.035f, 0.01f), kSize, kSize);
    const glm::ivec2 to = project(camera, eye + glm::vec3(0.014f, 0.035f, 0.01f), kSize, kSize);
    std::vector<int> edge;
    for (int x = from.x; x <= to.x; ++x) {
      const float forehead = luminance(image.pixel(x, from.y));
      for (int y = from.y; y < from.y + kSize / 10; ++y)
        if (luminance(image.pixel(x, y)) < 0.6f * forehead) {
          edge.push_back(y);
          break;
        }
    }
    QVERIFY2(edge.size() >= std::size_t(to.x - from.x), qPrintable(QString("the brow covers %1 of %2 columns").arg(edge.size()).arg(to.x - from.x + 1)));
    int worst = 0;
    for (std::size_t i = 1; i + 1 < edge.size(); ++i) worst = std::max(worst, std::abs(edge[i - 1] - 2 * edge[i] + edge[i + 1]));
    qInfo("the brow's upper edge over %zu columns: at most %d px off its neighbours' line", edge.size(), worst);
    QVERIFY(worst <= 1);
  }

  // Painted regions become code of the shader, each kind of shape written out as its own
  // expression: a sphere round the nose tip and a box round a mouth corner, painted with the
  // eyebrows' dark material, darken the pixels where they lie and nothing far from them.
  void aSphereAndABoxArePaintedWhereTheyLie() {
    model::Avatar avatar = avatar_;
    model::Part* head = nullptr;
    for (model::Part& part : avatar.parts)
      for (const model::Region& region : part.geometry.regions)
        if (region.id == "lips") head = &part;
    QVERIFY(head);
    const std::string skinMesh = avatar.findRegion("lips")->mesh;
    const std::string dark = avatar.findRegion("eyebrow_left")->material;
    auto addRegion = [&](const std::string& id, model::RegionShape shape) {
      model::Region region;
      region.id = id;
      region.mesh = skinMesh;
      region.material = dark;
      region.definition.include.push_back({{std::move(shape)}});
      head->geometry.regions.push_back(std::move(region));
      head->render.paintedRegions.push_back(id);
    };
    const glm::vec3 nose = avatar.findLandmark("nose_tip")->position, corner = avatar.findLandmark("mouth_corner_left")->position;
    model::RegionShape sphere;
    sphere.kind = model::RegionShape::Kind::Sphere;
    sphere.a = nose, sphere.radius = 0.006f;
    addRegion("test_sphere", sphere);
    model::RegionShape box;
    box.a = corner - glm::vec3(0.004f), box.b = corner + glm::vec3(0.004f), box.falloff = 0.001f;
    addRegion("test_box", box);
    // The sample's own painted regions of the skin (lips, mouth, brows, scalp) and these two.
    int painted = 0;
    for (const model::Part& part : avatar_.parts) painted += int(part.render.paintedRegions.size());
    QCOMPARE(int(render::fragmentPaint(avatar, *avatar.findMesh(skinMesh)).regions.size()), painted + 2);

    render::Camera camera;
    const render::Image before = renderView(render::CameraPreset::Face, model::restFrame(avatar_), &camera);
    QVERIFY(renderer_->load(avatar).ok());
    const render::Image after = renderView(render::CameraPreset::Face, model::restFrame(avatar));
    QVERIFY(renderer_->load(avatar_).ok());
    for (const glm::vec3& at : {nose, corner + glm::vec3(0.0025f, 0.0f, 0.0f)}) {
      const glm::ivec2 pixel = project(camera, at, kSize, kSize);
      const float was = luminance(before.pixel(pixel.x, pixel.y)), is = luminance(after.pixel(pixel.x, pixel.y));
      qInfo("at (%d, %d): luminance %.0f, painted %.0f", pixel.x, pixel.y, double(was), double(is));
      QVERIFY(is < 0.6f * was);
    }
    // The cheek, far from both, is as it was.
    const glm::ivec2 cheek = project(camera, avatar.findLandmark("eye_center_right")->position + glm::vec3(0.0f, -0.035f, 0.01f), kSize, kSize);
    QCOMPARE(luminance(after.pixel(cheek.x, cheek.y)), luminance(before.pixel(cheek.x, cheek.y)));
  }

  // The post-process smooths the stairs of the single-sampled picture as multisampling does,
  // about as well, and leaves everything away from an edge as it was. The body view covers a
  // part of the picture, and the filter runs on the avatar's rectangle alone: the background
  // beyond it must come out as it was too.
  void thePostProcessSmoothsEdgesLikeMultisampling_data() {
    QTest::addColumn<int>("view");
    QTest::newRow("face, the whole picture") << int(render::CameraPreset::Face);
    QTest::newRow("body, its rectangle") << int(render::CameraPreset::Body);
  }
  void thePostProcessSmoothsEdgesLikeMultisampling() {
    QFETCH(int, view);
    using Antialias = render::DrawOptions::Antialias;
    const render::Camera camera = render::frameAvatar(avatar_, render::CameraPreset(view), 1.0f);
    const model::AvatarFrame frame = model::restFrame(avatar_);
    auto draw = [&](Antialias antialias) {
      render::DrawOptions options;
      options.antialias = antialias;
      auto image = renderer_->render(frame, camera, options);
      if (!image) qFatal("%s", image.error().message.c_str());
      return std::move(image).value();
    };
    const render::Image multisampled = draw(Antialias::Multisample), stairs = draw(Antialias::None),
                        smoothed = draw(Antialias::PostProcess);
    auto difference = [](const render::Image& a, const render::Image& b, std::size_t pixel) {
      int most = 0;
      for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(a.rgba[4 * pixel + c]) - int(b.rgba[4 * pixel + c])));
      return most;
    };
    // Edge pixels: where multisampling changed the single-sampled picture.
    double stairsError = 0.0, smoothedError = 0.0, awayChange = 0.0;
    std::size_t edges = 0, away = 0;
    for (std::size_t i = 0; i < stairs.rgba.size() / 4; ++i) {
      if (difference(stairs, multisampled, i) > 8) {
        ++edges;
        stairsError += difference(stairs, multisampled, i);
        smoothedError += difference(smoothed, multisampled, i);
      } else {
        ++away;
        awayChange += difference(smoothed, stairs, i);
      }
    }
    QVERIFY(edges > 200);
    stairsError /= double(edges), smoothedError /= double(edges), awayChange /= double(away);
    qInfo("on %zu edge pixels: %.1f from the multisampled picture without smoothing, %.1f after the post-process; "
          "%.2f changed on average elsewhere",
          edges, stairsError, smoothedError, awayChange);
    QVERIFY(smoothedError < 0.6 * stairsError);
    QVERIFY(awayChange < 1.0);
  }

  void silhouetteIsSymmetric() {
    const render::Image image = renderView(render::CameraPreset::Face, model::restFrame(avatar_));
    int both = 0, either = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize / 2; ++x) {
        const bool a = !isBackground(image.pixel(x, y));
        const bool b = !isBackground(image.pixel(kSize - 1 - x, y));
        both += a && b;
        either += a || b;
      }
    QVERIFY(either > kSize * kSize / 8);
    const double iou = double(both) / double(either);
    // The hair's strands are grown at random, so its outline is a little uneven side to side.
    QVERIFY2(iou > 0.96, qPrintable(QString("silhouette mirror IoU %1").arg(iou)));
  }

  void bodyViewFitsTheWholeFigure() {
    const render::Image image = renderView(render::CameraPreset::Body, model::restFrame(avatar_));
    int top = kSize, bottom = -1;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        if (!isBackground(image.pixel(x, y))) {
          top = std::min(top, y);
          bottom = std::max(bottom, y);
        }
    QVERIFY(top > 0 && bottom < kSize - 1);           // nothing cut off
    QVERIFY(bottom - top > int(0.8 * kSize));         // and the figure fills the frame
  }

  void drawsTheEvaluatedFrame() {
    // Lift the skin by 3 cm: the face view must change where the face was.
    model::AvatarFrame frame = model::restFrame(avatar_);
    for (auto& p : frame.meshes[0].positions) p.y += 0.03f;
    const render::Image rest = renderView(render::CameraPreset::Face, model::restFrame(avatar_));
    const render::Image moved = renderView(render::CameraPreset::Face, frame);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < rest.rgba.size(); i += 4)
      changed += std::abs(int(rest.rgba[i]) - int(moved.rgba[i])) > 20;
    QVERIFY(changed > rest.rgba.size() / 4 / 20);
  }

  void anOpenedMouthIsDarkInside() {
    // The occlusion baked at load darkens what the rest pose hides: with the jaw dropped, the
    // mouth between the lips is far darker than the cheek beside it.
    auto face = face::loadFaceModel(avatar_);
    QVERIFY(face.ok());
    face::FaceBlend blend(face->rig, face->bound);
    blend.addActionUnits({{26, 1.0f}, {27, 1.0f}});
    model::AvatarFrame frame = model::restFrame(avatar_);
    face::evaluate(avatar_, face->rig, blend.pose(), frame);
    render::Camera camera;
    const render::Image image = renderView(render::CameraPreset::Face, frame, &camera);
    const auto& skin = frame.meshes[avatar_.meshIndex("skin").value()].positions;
    const glm::vec3 upper = skin[*avatar_.findLandmark("upper_lip_center")->vertex];
    const glm::vec3 lower = skin[*avatar_.findLandmark("lower_lip_center")->vertex];
    const glm::ivec2 mouth = project(camera, 0.5f * (upper + lower), kSize, kSize);
    const glm::vec3 cornerLeft = skin[*avatar_.findLandmark("mouth_corner_left")->vertex];
    const glm::ivec2 cheek = project(camera, cornerLeft + glm::vec3(0.02f, 0.02f, 0.0f), kSize, kSize);
    const float inside = luminance(image.pixel(mouth.x, mouth.y)), outside = luminance(image.pixel(cheek.x, cheek.y));
    QVERIFY2(inside < 0.5f * outside, qPrintable(QString("mouth %1, cheek %2").arg(inside).arg(outside)));
  }

  void camerasFrameAndOrbit() {
    geometry::Aabb box;
    box.extend(glm::vec3(-0.5f, 0.0f, -0.2f));
    box.extend(glm::vec3(0.5f, 1.8f, 0.3f));
    const render::Camera front = render::frameBox(box, 0.75f);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p = box.corner(corner);
      const glm::ivec2 at = project(front, p, 300, 400);
      QVERIFY2(at.x >= 0 && at.x < 300 && at.y >= 0 && at.y < 400, qPrintable(QString("corner %1 at %2,%3").arg(corner).arg(at.x).arg(at.y)));
    }
    // A quarter turn toward the avatar's left (+x) at the same distance, still on the target.
    const render::Camera side = render::orbit(front, 90.0f);
    QCOMPARE(side.target, front.target);
    QVERIFY(std::abs(glm::length(side.eye - side.target) - glm::length(front.eye - front.target)) < 1e-5f);
    QVERIFY(side.eye.x - side.target.x > 0.99f * glm::length(front.eye - front.target));
    const render::Camera back = render::orbit(front, 180.0f);
    QVERIFY(back.eye.z < back.target.z);

    // The box's rectangle on screen holds every corner's pixel, grown by the margin; nothing
    // when the box is out of the picture; no rectangle when it reaches behind the eye.
    const auto rect = render::screenRect(front, box, 300, 400, 2);
    QVERIFY(rect && !rect->empty());
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p = box.corner(corner);
      const glm::ivec2 at = project(front, p, 300, 400);  // rows from the top
      QVERIFY(at.x >= rect->x0 && at.x < rect->x1 && 399 - at.y >= rect->y0 && 399 - at.y < rect->y1);
    }
    QVERIFY(rect->x0 > 0 && rect->x1 < 300);  // the margin frameBox leaves
    geometry::Aabb aside = box;
    aside.min.x += 10.0f, aside.max.x += 10.0f;
    QVERIFY(render::screenRect(front, aside, 300, 400, 2)->empty());
    geometry::Aabb around = box;
    around.extend(front.eye + glm::vec3(0.0f, 0.0f, 0.5f));
    QVERIFY(!render::screenRect(front, around, 300, 400, 2));
  }

  void contactSheetsLayOutTheirCells() {
    std::vector<render::SheetCell> cells;
    for (std::uint8_t shade : {40, 120, 200}) {
      render::SheetCell cell{{30, 20, std::vector<std::uint8_t>(30 * 20 * 4, shade)}, "cell"};
      for (std::size_t i = 3; i < cell.image.rgba.size(); i += 4) cell.image.rgba[i] = 255;
      cells.push_back(std::move(cell));
    }
    const render::Image sheet = render::composeContactSheet(cells, 2, "title");
    QCOMPARE(sheet.width, 60);
    QVERIFY(sheet.height > 2 * 20);  // two rows, with labels and a title
    // Each cell's shade appears where reading order puts it; the empty fourth place is background.
    int first = -1, second = -1;
    for (int y = 0; y < sheet.height; ++y) {
      if (first < 0 && sheet.pixel(15, y)[0] == 40) first = y;
      if (second < 0 && sheet.pixel(15, y)[0] == 200) second = y;
    }
    QVERIFY(first >= 0 && second > first + 20);
    QCOMPARE(int(sheet.pixel(45, first + 10)[0]), 120);
    QCOMPARE(int(sheet.pixel(15, first + 10)[0]), 40);
    QVERIFY(isBackground(sheet.pixel(45, second + 10)));
  }

  void theRecorderHandsEveryFrameToItsSink() {
    QTemporaryDir dir;
    auto sink = render::pngFolder(dir.filePath("frames").toStdString());
    QVERIFY(sink.ok());
    model::AvatarFrame frame = model::restFrame(avatar_);
    std::vector<double> times;
    const render::Timeline timeline{-0.5, 4.0, 3};
    const auto recorded = render::recordFrames(*renderer_, render::frameAvatar(avatar_, render::CameraPreset::Face, 1.0f),
                                               render::videoDrawOptions(), timeline,
                                               [&](double t, model::AvatarFrame&) { times.push_back(t); }, frame, **sink);
    QVERIFY(recorded.ok());
    QCOMPARE(times, (std::vector<double>{-0.5, -0.25, 0.0}));
    QCOMPARE(QDir(dir.filePath("frames")).entryList({"*.png"}), (QStringList{"frame_00000.png", "frame_00001.png", "frame_00002.png"}));
    QCOMPARE(QImage(dir.filePath("frames/frame_00002.png")).size(), QSize(kSize, kSize));
  }

  void cleanupTestCase() { renderer_.reset(); }
};

QTEST_APPLESS_MAIN(TestRender)
#include "test_render.moc"
