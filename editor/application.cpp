#include "editor/application.h"

#include <QCoreApplication>
#include <QSurfaceFormat>

namespace avatara::editor {

void prepareApplication() {
  // OpenGL 3.3 core for any GL surface Qt makes; the viewport renders offscreen with its own
  // depth buffer and multisampling, so windows need neither.
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  QSurfaceFormat::setDefaultFormat(format);
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QCoreApplication::setOrganizationName(QStringLiteral("Avatara"));
  QCoreApplication::setApplicationName(QStringLiteral("avatara-editor"));
}

}  // namespace avatara::editor
