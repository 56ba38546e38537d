#include "apps/avatara/camera_file.h"

#include "render/camera.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/json_writer.h"

namespace avatara::cli {

Status writeCameraFile(const render::Camera& camera, const std::string& file) {
  JsonWriter json;
  const auto vec = [&](const glm::vec3& v) { json.beginArray().value(v.x).value(v.y).value(v.z).endArray(); };
  json.beginObject().key("eye");
  vec(camera.eye);
  json.key("target");
  vec(camera.target);
  json.key("fov").value(camera.verticalFovDegrees).key("near").value(camera.nearPlane).key("far").value(camera.farPlane).endObject();
  return writeFileAtomically(file, json.text() + "\n");
}

}  // namespace avatara::cli
