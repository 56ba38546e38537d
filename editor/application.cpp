#include "editor/application.h"

#include <QCoreApplication>
#include <QSurfaceFormat>

namespace avatara::editor {

void prepareApplication() {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  // 4× multisampling looks like the command line's pictures; AVATARA_EDITOR_SAMPLES=0 trades
  // it for about twice the frame rate under a software renderer.
  bool given = false;
  const int samples = qEnvironmentVariableIntValue("AVATARA_EDITOR_SAMPLES", &given);
  format.setSamples(given && samples >= 0 && samples <= 16 ? samples : 4);
  QSurfaceFormat::setDefaultFormat(format);
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QCoreApplication::setOrganizationName(QStringLiteral("Avatara"));
  QCoreApplication::setApplicationName(QStringLiteral("avatara-editor"));
}

}  // namespace avatara::editor
