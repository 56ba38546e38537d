// The 3D view of the avatar, drawn by render::OffscreenRenderer, the same renderer as the
// command line's pictures. It shows the document's face in the preview pose, deformed live,
// with an optional wireframe and a per-vertex overlay (a muscle's influence); it picks the
// surface under the cursor through a refitted BVH of the face mesh; it draws the selection's
// gizmos and the current tool's handles with QPainter over the image. Navigation: Alt+drag or
// the select tool's empty drag orbits, middle drag pans, the wheel zooms.
//
// A plain widget, not a QOpenGLWidget: the frame is read back and painted, which under a
// software renderer costs a few milliseconds where composing a GL widget into its window
// costs tens. While the scene changes (a slider, a drag, an orbit) frames are drawn without
// multisampling; once it has been still for a moment the same frame is drawn antialiased.
// Repaints that change only gizmos reuse the last picture.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QImage>
#include <QWidget>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "editor/tools/tool.h"
#include "editor/viewport/orbit_camera.h"
#include "runtime/geometry/triangle_bvh.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/model/level_of_detail.h"

class QTimer;

namespace avatara::render {
class OffscreenRenderer;
}

namespace avatara::editor {

class ToolManager;

class Viewport : public QWidget {
  Q_OBJECT

 public:
  Viewport(ToolContext context, ToolManager* tools, QWidget* parent = nullptr);
  ~Viewport() override;

  // The document's avatar is uploaded on the next paint; null shows nothing.
  void setDocument(AvatarDocument* document);

  const OrbitCamera& camera() const { return camera_; }
  void setCamera(const OrbitCamera& camera);
  void setPreset(ViewPreset preset);
  // Frames the selected muscle (or the face, with nothing selected).
  void frameSelected();
  void setWireframe(bool on);
  bool wireframe() const { return wireframe_; }

  // Evaluates the preview pose again (after an edit or a slider move) and repaints.
  void refreshPose();
  // Shows a frame evaluated elsewhere (a performance at some time) until the pose is next
  // refreshed. It must come from model::restFrame of the document's avatar.
  void showFrame(const model::AvatarFrame& frame);
  const model::AvatarFrame& frame() const { return frame_; }

  // The face mesh's surface under a widget point, on the mesh as it is drawn now.
  std::optional<geometry::SurfaceHit> pick(const QPointF& point) const;
  geometry::Ray rayAt(const QPointF& point) const;
  // A point of the scene in widget coordinates (nullopt behind the camera).
  std::optional<QPointF> project(const glm::vec3& p) const;
  // Where the ray through a widget point meets the plane through `anchor` facing the camera.
  glm::vec3 onViewPlane(const QPointF& point, const glm::vec3& anchor) const;
  // Widget pixels per mesh unit at a point's depth.
  float pixelsPerUnit(const glm::vec3& at) const;

  // Scene renders so far (repaints of gizmos over the last picture do not count).
  double framesDrawn() const { return framesDrawn_; }
  // Whether the picture on screen is the antialiased one (the scene has been still).
  bool settled() const { return settled_; }
  // Renders the scene as the next repaint would, without painting it: the renderer's share
  // of a frame, apart from the window system. Waits for the renderer to finish.
  void drawFrame(bool antialias = false);
  // The OpenGL renderer's name, or why there is none.
  std::string rendererName() const;

  // Draws the avatar at a level of detail (0 whole .. 3; kAutomaticLevel: by its height in the
  // view, as `--lod auto` picks). Editing, picking and the overlays stay on the whole mesh; the
  // level only changes what is drawn, each frame gathered onto its vertices. The levels are
  // made the first time one is asked for, and again after the rig changes.
  static constexpr int kAutomaticLevel = -1;
  void setLevelOfDetail(int level);
  std::size_t shownLevel() const { return shownLevel_; }

 signals:
  void hovered(const QString& description);
  // The level drawn changed (or the avatar it is drawn from): its number and triangles.
  void levelShown(int level, qulonglong triangles);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  // The picture must be drawn again (the pose, the camera, an overlay changed).
  void sceneChanged();
  // Makes the renderer at the widget's size and loads the document: false (with renderError_
  // set) when no OpenGL 3.3 context can be had.
  bool prepareRenderer();
  bool renderScene(bool antialias);
  void updateOverlay();
  // The overlay for a mesh of the document's avatar, gathered onto the level drawn.
  void setOverlay(std::size_t mesh, const std::vector<glm::vec4>& colours);
  // Which level this render draws; makes the levels when first needed.
  std::size_t levelToDraw();
  void paintGizmos(QPainter& painter);
  float aspect() const;

  ToolContext context_;
  ToolManager* tools_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::string renderError_;
  QImage picture_;  // the last render, at device pixels
  QTimer* settle_ = nullptr;
  bool needsUpload_ = false, frameDirty_ = true, overlayDirty_ = true, sceneDirty_ = true;
  bool settled_ = false;
  bool performing_ = false;  // showing a frame from showFrame(): no editing gizmos over it
  OrbitCamera camera_;
  bool wireframe_ = false;
  model::AvatarFrame frame_;
  geometry::TriangleBvh bvh_;
  int requestedLevel_ = 0;
  std::size_t shownLevel_ = 0;
  std::vector<model::Avatar> levels_;     // [0] unused: level 0 is the document's avatar
  std::vector<model::LevelMap> levelMaps_;
  model::AvatarFrame levelFrame_;
  model::LevelSelector levelSelector_;
  enum class Drag { None, Orbit, Pan, Tool } drag_ = Drag::None;
  QPointF last_;
  double framesDrawn_ = 0;
};

}  // namespace avatara::editor
