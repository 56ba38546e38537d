// Renders evaluated avatar frames without a window: an OpenGL 3.3 core context on an offscreen
// surface, drawing into a multisampled framebuffer that is resolved and read back (or, for a
// draw without antialiasing, straight into the plain one). Under Xvfb this is Mesa's llvmpipe.
// The command line renders through it, and so does the editor's viewport: reading a frame back
// and painting it costs a few milliseconds there, where composing a QOpenGLWidget into its
// window costs tens. The Qt types stay behind a pointer to the implementation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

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

struct DrawOptions {
  // How edges are smoothed. Multisample draws through the multisampled framebuffer (none
  // without RenderOptions::samples); PostProcess draws single-sampled and then smooths the
  // picture's edges (shaders::kPostAntialiasFragment), at a fraction of multisampling's cost
  // under a software renderer; None leaves the stairs.
  enum class Antialias { None, Multisample, PostProcess };
  Antialias antialias = Antialias::Multisample;
  // A soft studio grey: light enough to read the dark hair and inner mouth against it.
  glm::vec3 background{0.23f, 0.25f, 0.28f};
  std::optional<glm::vec4> wireframe;  // the meshes' edges over the surface, in this colour
};

// "multisample", "post-process" or "none", as the command line's --antialias takes them.
std::optional<DrawOptions::Antialias> antialiasFromString(const std::string& text);

class OffscreenRenderer {
 public:
  // Needs a QGuiApplication (see GuiSession). Fails with a message when no OpenGL 3.3 core
  // context can be made, e.g. without an X server.
  static Result<std::unique_ptr<OffscreenRenderer>> create(const RenderOptions& options);
  ~OffscreenRenderer();

  // Uploads meshes, textures and material groups; the avatar must outlive the renderer's use.
  Status load(const model::Avatar& avatar);
  // Draws a frame of the loaded avatar; the image is read back only when asked for.
  Status draw(const model::AvatarFrame& frame, const Camera& camera, const DrawOptions& options = {});
  Image readImage();
  Result<Image> render(const model::AvatarFrame& frame, const Camera& camera, const DrawOptions& options = {});

  // The same in steps, for a view that draws one pose many times (orbiting, overlays):
  // upload a pose once, then draw it as often as needed.
  void upload(const model::AvatarFrame& frame);
  // Colours over one mesh's vertices, alpha 0 leaving a vertex alone; empty takes them off.
  void setOverlay(std::size_t mesh, std::span<const glm::vec4> colours);
  Status drawUploaded(const Camera& camera, const DrawOptions& draw = {});
  // The last drawn picture as 32-bit 0xAARRGGBB words in native byte order (Qt's
  // QImage::Format_RGB32), rows top to bottom, `stride` bytes apart: what a widget paints
  // without converting a pixel.
  void readArgb32(std::uint8_t* pixels, std::size_t stride);
  // A new picture size; the loaded avatar stays.
  Status resize(int width, int height);

  // Blocks until the GPU (or llvmpipe) has finished, so benchmarks time real work.
  void finish();

  const RenderOptions& options() const;
  std::string glRenderer() const;

 private:
  struct Impl;
  explicit OffscreenRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class VirtualDisplay;

// Owns the QGuiApplication that Qt's OpenGL classes need, if the process has none yet.
class GuiSession {
 public:
  // For programs that may run without a display: starts a private Xvfb first when there is
  // none (VirtualDisplay), or fails with a one-line hint.
  static Result<std::unique_ptr<GuiSession>> open();
  GuiSession();
  ~GuiSession();
  GuiSession(const GuiSession&) = delete;
  GuiSession& operator=(const GuiSession&) = delete;

 private:
  struct Impl;
  std::unique_ptr<VirtualDisplay> display_;  // declared first: it outlives the application
  std::unique_ptr<Impl> impl_;
};

}  // namespace avatara::render
