#include "editor/application.h"

#include <QCoreApplication>
#include <QSurfaceFormat>

namespace avatara::editor {

void prepareApplication() {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  QSurfaceFormat::setDefaultFormat(format);
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QCoreApplication::setOrganizationName(QStringLiteral("Avatara"));
  QCoreApplication::setApplicationName(QStringLiteral("avatara-editor"));
}

}  // namespace avatara::editor
