#include "render/offscreen_renderer.h"

#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QSurfaceFormat>

#include "render/avatar_drawable.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::render {

struct OffscreenRenderer::Impl {
  RenderOptions options;
  QOffscreenSurface surface;
  QOpenGLContext context;
  QOpenGLFunctions_3_3_Core* gl = nullptr;
  std::unique_ptr<QOpenGLFramebufferObject> multisampled;
  std::unique_ptr<QOpenGLFramebufferObject> resolved;
  AvatarDrawable drawable;

  ~Impl() {
    if (context.makeCurrent(&surface)) {
      drawable.release();
      multisampled.reset();
      resolved.reset();
      context.doneCurrent();
    }
  }
};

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

  const QSize size(options.width, options.height);
  QOpenGLFramebufferObjectFormat msFormat;
  msFormat.setAttachment(QOpenGLFramebufferObject::Depth);
  msFormat.setSamples(std::max(options.samples, 0));
  msFormat.setInternalTextureFormat(GL_RGBA8);
  impl->multisampled = std::make_unique<QOpenGLFramebufferObject>(size, msFormat);
  QOpenGLFramebufferObjectFormat plain;
  plain.setInternalTextureFormat(GL_RGBA8);
  impl->resolved = std::make_unique<QOpenGLFramebufferObject>(size, plain);
  if (!impl->multisampled->isValid() || !impl->resolved->isValid())
    return Error{"cannot create a " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                 " framebuffer"};
  return std::unique_ptr<OffscreenRenderer>(new OffscreenRenderer(std::move(impl)));
}

Status OffscreenRenderer::load(const model::Avatar& avatar) {
  impl_->context.makeCurrent(&impl_->surface);
  return impl_->drawable.create(*impl_->gl, avatar);
}

Status OffscreenRenderer::draw(const model::AvatarFrame& frame, const Camera& camera) {
  auto& gl = *impl_->gl;
  if (!impl_->context.makeCurrent(&impl_->surface)) return Error{"lost the OpenGL context"};
  impl_->multisampled->bind();
  gl.glViewport(0, 0, impl_->options.width, impl_->options.height);
  // A soft studio grey: light enough to read the dark hair and inner mouth against it.
  gl.glClearColor(0.23f, 0.25f, 0.28f, 1.0f);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  impl_->drawable.update(frame);
  impl_->drawable.draw(camera, float(impl_->options.width) / float(impl_->options.height));
  impl_->multisampled->release();
  QOpenGLFramebufferObject::blitFramebuffer(impl_->resolved.get(), impl_->multisampled.get());
  return success();
}

Image OffscreenRenderer::readImage() {
  impl_->context.makeCurrent(&impl_->surface);
  auto& gl = *impl_->gl;
  Image image;
  image.width = impl_->options.width;
  image.height = impl_->options.height;
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  impl_->resolved->bind();
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  impl_->resolved->release();
  // OpenGL's rows run bottom to top.
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height / 2; ++y)
    std::swap_ranges(image.rgba.begin() + y * row, image.rgba.begin() + (y + 1) * row,
                     image.rgba.begin() + (image.height - 1 - y) * row);
  return image;
}

Result<Image> OffscreenRenderer::render(const model::AvatarFrame& frame, const Camera& camera) {
  AVATARA_CHECK(draw(frame, camera));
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

GuiSession::~GuiSession() = default;

}  // namespace avatara::render
