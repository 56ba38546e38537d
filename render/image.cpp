#include "render/image.h"

#include <QBuffer>
#include <QImage>

#include "runtime/core/atomic_file.h"

namespace avatara::render {

Status writePng(const Image& image, const std::filesystem::path& file) {
  const QImage view(image.rgba.data(), image.width, image.height, image.width * 4, QImage::Format_RGBA8888);
  QByteArray encoded;
  QBuffer buffer(&encoded);
  buffer.open(QIODevice::WriteOnly);
  if (!view.save(&buffer, "PNG")) return errorAt(file.string(), "cannot encode the PNG");
  return writeFileAtomically(file, std::string_view(encoded.constData(), std::size_t(encoded.size())));
}

}  // namespace avatara::render
