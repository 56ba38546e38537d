#include "editor/screenshot.h"

#include <QApplication>
#include <QBuffer>
#include <QDockWidget>
#include <QLineEdit>
#include <QElapsedTimer>
#include <QImage>
#include <QPixmap>

#include "editor/document/avatar_document.h"
#include "editor/main_window.h"
#include "editor/document/motion_document.h"
#include "editor/panels/annotation_panel.h"
#include "editor/panels/clips_panel.h"
#include "editor/panels/preview_panel.h"
#include "editor/preview/performance_preview.h"
#include "runtime/player/performance_player.h"
#include "editor/tools/tool_manager.h"
#include "editor/viewport/viewport.h"
#include "runtime/body/rig.h"
#include "runtime/core/atomic_file.h"
#include "editor/editor_state.h"

namespace avatara::editor {

Status takeScreenshot(const ScreenshotRequest& request) {
  MainWindow window;
  window.resize(request.width, request.height);
  window.show();
  window.activateWindow();
  if (!window.openFile(request.avatar)) return errorAt(request.avatar.toStdString(), "cannot be opened (see the message above)");
  if (!request.muscle.isEmpty()) {
    const std::string name = request.muscle.toStdString();
    if (!window.document()->ownerOf(name)) return errorAt(request.avatar.toStdString(), "has no muscle named '" + name + "'");
    window.state()->selectMuscle(name);
    window.state()->setContraction(name, request.contraction);
    window.viewport()->frameSelected();
    // Close enough to see the muscle's cone and its neighbours.
    OrbitCamera camera = window.viewport()->camera();
    camera.orbit(18.0f, 4.0f);
    window.viewport()->setCamera(camera);
  }
  if (!request.tool.isEmpty()) {
    if (!window.tools()->find(request.tool)) return Error{"there is no tool '" + request.tool.toStdString() + "' (select, muscle or brush)"};
    window.tools()->select(request.tool);
  }
  if (!request.region.isEmpty()) {
    const std::string name = request.region.toStdString();
    if (!window.document()->layout().findRegion(name)) return errorAt(window.document()->layoutPath().string(), "has no region named '" + name + "'");
    window.state()->selectRegion(name);
  }
  if (!request.joint.isEmpty()) {
    const body::Rig* rig = window.document()->rig();
    if (!rig || !rig->skeleton.find(request.joint.toStdString()))
      return errorAt(request.avatar.toStdString(), "has no joint named '" + request.joint.toStdString() + "'");
    window.state()->selectJoint(request.joint.toStdString());
  }
  if (!request.view.isEmpty()) {
    const std::pair<const char*, ViewPreset> views[] = {{"face", ViewPreset::Face}, {"bust", ViewPreset::Bust}, {"body", ViewPreset::Body},
                                                        {"left", ViewPreset::Left}, {"right", ViewPreset::Right}};
    bool known = false;
    for (const auto& [name, preset] : views)
      if (request.view == QLatin1String(name)) {
        window.viewport()->setPreset(preset);
        known = true;
      }
    if (!known) return Error{"--view must be face, bust, body, left or right, got '" + request.view.toStdString() + "'"};
  }
  window.viewport()->setLevelOfDetail(request.level);
  if (!request.motionDb.isEmpty() && !window.openMotionDatabase(request.motionDb))
    return errorAt(request.motionDb.toStdString(), "cannot be opened as a unit database");
  if (!request.annotateClip.isEmpty()) {
    MotionDocument* motion = window.motionDocument();
    bool isId = false;
    long long clip = request.annotateClip.toLongLong(&isId);
    if (!isId)
      for (const auto& c : motion->clips())
        if (QString::fromStdString(c.name) == request.annotateClip) clip = c.id;
    if (!motion->clip(clip)) return errorAt(request.motionDb.toStdString(), "has no clip '" + request.annotateClip.toStdString() + "'");
    if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("clipsDock"))) dock->raise();
    window.clipsPanel()->chooseClip(clip);
    AnnotationPanel* panel = window.annotationPanel();
    if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("annotationDock"))) {
      dock->raise();
      window.resizeDocks({dock}, {260}, Qt::Vertical);
    }
    double frame = request.at >= 0.0 ? request.at * motion->database().framesPerSecond() : 0.0;
    if (request.at < 0.0) {
      for (const auto& u : motion->units(clip)->units)
        if (auto stroke = u.phases.find("stroke"); stroke != u.phases.end() && !u.annotations.empty()) {
          frame = stroke->second;
          panel->selectUnit(u.id);
          window.clipsPanel()->selectUnit(u.id);
          break;
        }
    }
    panel->seek(frame);
  }
  if (!request.say.isEmpty()) {
    PreviewPanel* panel = window.previewPanel();
    if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("previewDock"))) {
      dock->raise();
      window.resizeDocks({dock}, {260}, Qt::Vertical);
    }
    panel->findChild<QLineEdit*>(QStringLiteral("previewText"))->setText(request.say);
    panel->speak();
    QElapsedTimer waited;
    waited.start();
    while (!panel->preview()->player()) {
      QApplication::processEvents(QEventLoop::AllEvents, 50);
      if (waited.elapsed() > 60000) return Error{"the sentence was not scheduled within 60 s"};
    }
    const player::PerformancePlayer& player = *panel->preview()->player();
    panel->seek(request.at >= 0.0 ? request.at : 0.5 * (player.begin() + player.end()));
  }
  // Let the window map and the viewport draw its still, antialiased picture.
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 1500 || !window.viewport()->settled()) {
    QApplication::processEvents(QEventLoop::AllEvents, 50);
    if (clock.elapsed() > 20000) return Error{"the viewport did not draw within 20 s"};
  }
  const QImage image = window.grab().toImage();
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return errorAt(request.png.toStdString(), "cannot encode the screenshot");
  return writeFileAtomically(request.png.toStdString(), std::string_view(bytes.constData(), std::size_t(bytes.size())));
}

}  // namespace avatara::editor
