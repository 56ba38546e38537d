// Renders evaluated avatar frames without a window: an OpenGL 3.3 core context on an offscreen
// surface, drawing into a multisampled framebuffer that is resolved and read back. Under Xvfb
// this is Mesa's llvmpipe. The Qt types stay behind a pointer to the implementation.
#pragma once

#include <memory>

#include "render/camera.h"
#include "render/image.h"
#include "runtime/core/result.h"
#include "runtime/fwd.h"

namespace avatara::render {

struct RenderOptions {
  int width = 1280;
  int height = 720;
  int samples = 4;  // multisampling; 0 turns it off
};

class OffscreenRenderer {
 public:
  // Needs a QGuiApplication (see GuiSession). Fails with a message when no OpenGL 3.3 core
  // context can be made, e.g. without an X server.
  static Result<std::unique_ptr<OffscreenRenderer>> create(const RenderOptions& options);
  ~OffscreenRenderer();

  // Uploads meshes, textures and material groups; the avatar must outlive the renderer's use.
  Status load(const model::Avatar& avatar);
  // Draws a frame of the loaded avatar; the image is read back only when asked for.
  Status draw(const model::AvatarFrame& frame, const Camera& camera);
  Image readImage();
  Result<Image> render(const model::AvatarFrame& frame, const Camera& camera);

  // Blocks until the GPU (or llvmpipe) has finished, so benchmarks time real work.
  void finish();

  const RenderOptions& options() const;
  std::string glRenderer() const;

 private:
  struct Impl;
  explicit OffscreenRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Owns the QGuiApplication that Qt's OpenGL classes need, if the process has none yet.
class GuiSession {
 public:
  GuiSession();
  ~GuiSession();
  GuiSession(const GuiSession&) = delete;
  GuiSession& operator=(const GuiSession&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace avatara::render
