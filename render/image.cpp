#include "render/image.h"

#include <QImage>
#include <QSaveFile>
#include <QString>

namespace avatara::render {

Status writePng(const Image& image, const std::filesystem::path& file) {
  const QImage view(image.rgba.data(), image.width, image.height, image.width * 4, QImage::Format_RGBA8888);
  QSaveFile out(QString::fromStdString(file.string()));
  if (!out.open(QIODevice::WriteOnly))
    return errorAt(file.string(), "cannot write: " + out.errorString().toStdString());
  if (!view.save(&out, "PNG")) {
    out.cancelWriting();
    return errorAt(file.string(), "cannot encode the PNG");
  }
  if (!out.commit()) return errorAt(file.string(), "cannot write: " + out.errorString().toStdString());
  return success();
}

}  // namespace avatara::render
