#include "render/offscreen_renderer.h"

#include <unistd.h>

#include <algorithm>
#include <bit>

#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVersionFunctionsFactory>
#include <QSurfaceFormat>

#include "render/avatar_drawable.h"
#include "render/camera.h"
#include "render/shaders.h"
#include "render/virtual_display.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::render {

struct OffscreenRenderer::Impl {
  RenderOptions options;
  QOffscreenSurface surface;
  QOpenGLContext context;
  QOpenGLFunctions_3_3_Core* gl = nullptr;
  std::unique_ptr<QOpenGLFramebufferObject> multisampled;  // only with options.samples > 0
  std::unique_ptr<QOpenGLFramebufferObject> resolved;      // what is read back
  std::unique_ptr<QOpenGLFramebufferObject> unsmoothed;    // drawn into before the post-process (made when first needed)
  std::unique_ptr<QOpenGLShaderProgram> postAntialias;
  unsigned emptyVao = 0;                                    // the full-screen triangle needs no buffers, but a VAO
  std::vector<std::uint8_t> readback;                      // rows bottom to top, as OpenGL gives them
  AvatarDrawable drawable;

  Status makeFramebuffers() {
    const QSize size(options.width, options.height);
    multisampled.reset();
    unsmoothed.reset();
    if (options.samples > 0) {
      QOpenGLFramebufferObjectFormat msFormat;
      msFormat.setAttachment(QOpenGLFramebufferObject::Depth);
      msFormat.setSamples(options.samples);
      msFormat.setInternalTextureFormat(GL_RGBA8);
      multisampled = std::make_unique<QOpenGLFramebufferObject>(size, msFormat);
    }
    QOpenGLFramebufferObjectFormat plain;
    plain.setAttachment(QOpenGLFramebufferObject::Depth);
    plain.setInternalTextureFormat(GL_RGBA8);
    resolved = std::make_unique<QOpenGLFramebufferObject>(size, plain);
    if ((multisampled && !multisampled->isValid()) || !resolved->isValid())
      return Error{"cannot create a " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                   " framebuffer"};
    return success();
  }

  // The single-sampled picture, bilinearly sampled and clamped for the post-process.
  Status makeUnsmoothed() {
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::Depth);
    format.setInternalTextureFormat(GL_RGBA8);
    unsmoothed = std::make_unique<QOpenGLFramebufferObject>(QSize(options.width, options.height), format);
    if (!unsmoothed->isValid()) return Error{"cannot create the framebuffer to smooth"};
    gl->glBindTexture(GL_TEXTURE_2D, unsmoothed->texture());
    gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl->glBindTexture(GL_TEXTURE_2D, 0);
    return success();
  }

  Status makePostAntialias() {
    auto program = std::make_unique<QOpenGLShaderProgram>();
    if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kFullScreenVertex) ||
        !program->addShaderFromSourceCode(QOpenGLShader::Fragment, shaders::kPostAntialiasFragment) || !program->link())
      return Error{"cannot build the antialiasing shader: " + program->log().toStdString()};
    postAntialias = std::move(program);
    gl->glGenVertexArrays(1, &emptyVao);
    return success();
  }

  // From `unsmoothed` into `resolved`, over `rect` only: beyond it the picture is the
  // background, which the filter leaves as it is, so a clear stands in for the filter there.
  // (llvmpipe pays the filter's taps for every pixel it covers; a body seen whole covers a
  // fifth of a wide frame.)
  void smooth(const glm::vec3& background, const PixelRect& rect) {
    resolved->bind();
    gl->glViewport(0, 0, options.width, options.height);
    gl->glDisable(GL_DEPTH_TEST);
    const bool whole = rect.x0 == 0 && rect.y0 == 0 && rect.x1 == options.width && rect.y1 == options.height;
    if (!whole) {
      gl->glClearColor(background.r, background.g, background.b, 1.0f);
      gl->glClear(GL_COLOR_BUFFER_BIT);
      gl->glEnable(GL_SCISSOR_TEST);
      gl->glScissor(rect.x0, rect.y0, rect.x1 - rect.x0, rect.y1 - rect.y0);
    }
    postAntialias->bind();
    postAntialias->setUniformValue("uPicture", 0);
    postAntialias->setUniformValue("uTexel", 1.0f / float(options.width), 1.0f / float(options.height));
    gl->glActiveTexture(GL_TEXTURE0);
    gl->glBindTexture(GL_TEXTURE_2D, unsmoothed->texture());
    gl->glBindVertexArray(emptyVao);
    gl->glDrawArrays(GL_TRIANGLES, 0, 3);
    gl->glBindVertexArray(0);
    gl->glBindTexture(GL_TEXTURE_2D, 0);
    gl->glDisable(GL_SCISSOR_TEST);
    postAntialias->release();
    resolved->release();
  }

  // glReadPixels into `readback`: the picture with its rows bottom to top.
  void read(GLenum order) {
    readback.resize(static_cast<std::size_t>(options.width) * options.height * 4);
    resolved->bind();
    gl->glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl->glReadPixels(0, 0, options.width, options.height, order, GL_UNSIGNED_BYTE, readback.data());
    resolved->release();
  }

  ~Impl() {
    if (context.makeCurrent(&surface)) {
      drawable.release();
      postAntialias.reset();
      if (emptyVao) gl->glDeleteVertexArrays(1, &emptyVao);
      unsmoothed.reset();
      multisampled.reset();
      resolved.reset();
      context.doneCurrent();
    }
  }
};

std::optional<DrawOptions::Antialias> antialiasFromString(const std::string& text) {
  if (text == "multisample") return DrawOptions::Antialias::Multisample;
  if (text == "post-process") return DrawOptions::Antialias::PostProcess;
  if (text == "none") return DrawOptions::Antialias::None;
  return std::nullopt;
}

OffscreenRenderer::OffscreenRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OffscreenRenderer::~OffscreenRenderer() = default;

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::create(const RenderOptions& options) {
  if (!QGuiApplication::instance()) return Error{"rendering needs a GuiSession (QGuiApplication) first"};
  if (options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384)
    return Error{"image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                 " is out of range (1..16384 each way)"};

  auto impl = std::make_unique<Impl>();
  impl->options = options;
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  impl->surface.setFormat(format);
  impl->surface.create();
  impl->context.setFormat(format);
  if (!impl->context.create() || !impl->surface.isValid() || !impl->context.makeCurrent(&impl->surface))
    return Error{"cannot create an OpenGL context (is an X server running? try xvfb-run -a)"};
  const QSurfaceFormat got = impl->context.format();
  if (got.majorVersion() * 10 + got.minorVersion() < 33)
    return Error{"OpenGL 3.3 core is needed, the driver gives " + std::to_string(got.majorVersion()) + "." +
                 std::to_string(got.minorVersion())};
  impl->gl = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(&impl->context);
  if (!impl->gl) return Error{"cannot resolve the OpenGL 3.3 core functions"};

  impl->options.samples = std::clamp(options.samples, 0, 16);
  AVATARA_CHECK(impl->makeFramebuffers());
  return std::unique_ptr<OffscreenRenderer>(new OffscreenRenderer(std::move(impl)));
}

Status OffscreenRenderer::load(const model::Avatar& avatar) {
  impl_->context.makeCurrent(&impl_->surface);
  return impl_->drawable.create(*impl_->gl, avatar);
}

Status OffscreenRenderer::draw(const model::AvatarFrame& frame, const Camera& camera, const DrawOptions& options) {
  if (!impl_->drawable.created()) return Error{"no avatar was loaded into the renderer to draw"};
  upload(frame);
  return drawUploaded(camera, options);
}

void OffscreenRenderer::upload(const model::AvatarFrame& frame) {
  impl_->context.makeCurrent(&impl_->surface);
  impl_->drawable.update(frame);
}

void OffscreenRenderer::setOverlay(std::size_t mesh, std::span<const glm::vec4> colours) {
  impl_->context.makeCurrent(&impl_->surface);
  impl_->drawable.setOverlay(mesh, colours);
}

Status OffscreenRenderer::drawUploaded(const Camera& camera, const DrawOptions& draw) {
  Impl& impl = *impl_;
  auto& gl = *impl.gl;
  if (!impl.context.makeCurrent(&impl.surface)) return Error{"lost the OpenGL context"};
  using Antialias = DrawOptions::Antialias;
  const bool smoothing = draw.antialias == Antialias::PostProcess;
  if (smoothing && !impl.unsmoothed) AVATARA_CHECK(impl.makeUnsmoothed());
  if (smoothing && !impl.postAntialias) AVATARA_CHECK(impl.makePostAntialias());
  QOpenGLFramebufferObject* target = smoothing ? impl.unsmoothed.get()
                                     : draw.antialias == Antialias::Multisample && impl.multisampled ? impl.multisampled.get()
                                                                                                    : impl.resolved.get();
  target->bind();
  gl.glViewport(0, 0, impl.options.width, impl.options.height);
  gl.glClearColor(draw.background.r, draw.background.g, draw.background.b, 1.0f);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const float aspect = float(impl.options.width) / float(impl.options.height);
  Status drawn = impl.drawable.draw(camera, aspect);
  if (drawn && draw.wireframe) drawn = impl.drawable.drawWireframe(camera, aspect, *draw.wireframe);
  target->release();
  AVATARA_CHECK(drawn);
  if (smoothing) {
    // The filter reads at most 4 pixels away (shaders::kPostAntialiasFragment): 6 keeps every
    // pixel whose neighbourhood holds any of the avatar.
    constexpr int kFilterReach = 6;
    const geometry::Aabb& box = impl.drawable.bounds();
    const PixelRect whole{0, 0, impl.options.width, impl.options.height};
    const auto rect = box.empty() ? std::optional<PixelRect>(whole)
                                    : screenRect(camera, box, impl.options.width, impl.options.height, kFilterReach);
    impl.smooth(draw.background, rect.value_or(whole));
  }
  else if (target != impl.resolved.get()) QOpenGLFramebufferObject::blitFramebuffer(impl.resolved.get(), target);
  return success();
}

Image OffscreenRenderer::readImage() {
  impl_->context.makeCurrent(&impl_->surface);
  Image image;
  image.width = impl_->options.width;
  image.height = impl_->options.height;
  impl_->read(GL_RGBA);
  // OpenGL's rows run bottom to top.
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  image.rgba.resize(row * image.height);
  for (int y = 0; y < image.height; ++y)
    std::copy_n(impl_->readback.begin() + (image.height - 1 - y) * row, row, image.rgba.begin() + y * row);
  return image;
}

void OffscreenRenderer::readArgb32(std::uint8_t* pixels, std::size_t stride) {
  impl_->context.makeCurrent(&impl_->surface);
  // BGRA bytes are 0xAARRGGBB words on a little-endian machine, ARGB bytes on a big-endian one.
  impl_->read(std::endian::native == std::endian::little ? GL_BGRA : GL_RGBA);
  const std::size_t row = static_cast<std::size_t>(impl_->options.width) * 4;
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < impl_->readback.size(); i += 4) std::rotate(&impl_->readback[i], &impl_->readback[i + 3], &impl_->readback[i + 4]);
  for (int y = 0; y < impl_->options.height; ++y)
    std::copy_n(impl_->readback.begin() + (impl_->options.height - 1 - y) * row, row, pixels + y * stride);
}

Status OffscreenRenderer::resize(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    return Error{"image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range (1..16384 each way)"};
  if (width == impl_->options.width && height == impl_->options.height) return success();
  if (!impl_->context.makeCurrent(&impl_->surface)) return Error{"lost the OpenGL context"};
  impl_->options.width = width;
  impl_->options.height = height;
  return impl_->makeFramebuffers();
}

Result<Image> OffscreenRenderer::render(const model::AvatarFrame& frame, const Camera& camera, const DrawOptions& options) {
  AVATARA_CHECK(draw(frame, camera, options));
  return readImage();
}

void OffscreenRenderer::finish() {
  impl_->context.makeCurrent(&impl_->surface);
  impl_->gl->glFinish();
}

const RenderOptions& OffscreenRenderer::options() const { return impl_->options; }

std::string OffscreenRenderer::glRenderer() const {
  impl_->context.makeCurrent(&impl_->surface);
  return reinterpret_cast<const char*>(impl_->gl->glGetString(GL_RENDERER));
}

struct GuiSession::Impl {
  int argc = 1;
  char name[8] = "avatara";
  char* argv[2] = {name, nullptr};
  std::unique_ptr<QGuiApplication> app;
};

GuiSession::GuiSession() : impl_(std::make_unique<Impl>()) {
  if (QGuiApplication::instance()) return;
  // Qt falls back to /tmp/runtime-$USER without XDG_RUNTIME_DIR but warns on stderr, which
  // would muddle the one-line errors of command-line tools; make the fallback explicit.
  if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
    const QString dir = QDir::tempPath() + "/runtime-" + QString::number(getuid());
    QDir().mkpath(dir);
    QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    qputenv("XDG_RUNTIME_DIR", dir.toLocal8Bit());
  }
  impl_->app = std::make_unique<QGuiApplication>(impl_->argc, impl_->argv);
}

Result<std::unique_ptr<GuiSession>> GuiSession::open() {
  std::unique_ptr<VirtualDisplay> display;
  if (!QGuiApplication::instance()) {
    AVATARA_TRY(started, VirtualDisplay::startIfNeeded());
    display = std::move(started);
  }
  auto session = std::make_unique<GuiSession>();
  session->display_ = std::move(display);
  return session;
}

GuiSession::~GuiSession() = default;

}  // namespace avatara::render
