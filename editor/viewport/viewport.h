// The 3D view of the avatar: a QOpenGLWidget drawing through render::AvatarDrawable, the same
// renderer as the command line's pictures. It shows the document's face in the preview pose,
// deformed live, with an optional wireframe and a per-vertex overlay (a muscle's influence);
// it picks the surface under the cursor through a refitted BVH of the face mesh; it draws the
// selection's gizmos and the current tool's handles with QPainter over the image. Navigation:
// Alt+drag or the select tool's empty drag orbits, middle drag pans, the wheel zooms.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <QOpenGLWidget>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "editor/tools/tool.h"
#include "editor/viewport/orbit_camera.h"
#include "runtime/geometry/triangle_bvh.h"
#include "runtime/model/avatar_frame.h"

class QOpenGLFunctions_3_3_Core;

namespace avatara::render {
class AvatarDrawable;
}

namespace avatara::editor {

class ToolManager;

class Viewport : public QOpenGLWidget {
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

  double framesDrawn() const { return framesDrawn_; }
  // Draws a frame into the widget's framebuffer (the context must be current): paintGL
  // without presenting it, for measuring the renderer apart from the window system.
  void drawFrame();

 signals:
  void hovered(const QString& description);

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void upload();
  void updateOverlay();
  void paintGizmos(QPainter& painter);
  float aspect() const;

  class Overlay;
  Overlay* overlay_ = nullptr;
  ToolContext context_;
  ToolManager* tools_;
  QOpenGLFunctions_3_3_Core* gl_ = nullptr;
  std::unique_ptr<render::AvatarDrawable> drawable_;
  bool needsUpload_ = false, frameDirty_ = true, overlayDirty_ = true;
  OrbitCamera camera_;
  bool wireframe_ = false;
  model::AvatarFrame frame_;
  geometry::TriangleBvh bvh_;
  enum class Drag { None, Orbit, Pan, Tool } drag_ = Drag::None;
  QPointF last_;
  double framesDrawn_ = 0;
};

}  // namespace avatara::editor
