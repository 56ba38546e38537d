#include "apps/avatara/obj_writer.h"

#include <cstdio>
#include <string>

#include <QSaveFile>

#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::cli {

Status writeObj(const model::Avatar& avatar, const model::AvatarFrame& frame, const std::filesystem::path& file) {
  QSaveFile out(QString::fromStdString(file.string()));
  if (!out.open(QIODevice::WriteOnly)) return errorAt(file.string(), "cannot write: " + out.errorString().toStdString());
  std::string text = "# " + avatar.name + " (" + avatar.units + "), written by avatara\n";
  char line[128];
  std::size_t base = 1;
  for (const model::MeshFrame& mesh : frame.meshes) {
    text += "o " + mesh.instance->id + "\n";
    for (const auto& p : mesh.positions) {
      std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", double(p.x), double(p.y), double(p.z));
      text += line;
    }
    for (const auto& n : mesh.normals) {
      std::snprintf(line, sizeof line, "vn %.5f %.5f %.5f\n", double(n.x), double(n.y), double(n.z));
      text += line;
    }
    for (const auto& t : mesh.instance->mesh.triangles) {
      const std::size_t a = base + t[0], b = base + t[1], c = base + t[2];
      std::snprintf(line, sizeof line, "f %zu//%zu %zu//%zu %zu//%zu\n", a, a, b, b, c, c);
      text += line;
    }
    base += mesh.positions.size();
  }
  if (out.write(text.data(), qint64(text.size())) != qint64(text.size()) || !out.commit())
    return errorAt(file.string(), "cannot write: " + out.errorString().toStdString());
  return success();
}

}  // namespace avatara::cli
