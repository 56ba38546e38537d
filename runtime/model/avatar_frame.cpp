#include "runtime/model/avatar_frame.h"

#include <algorithm>

namespace avatara::model {

AvatarFrame restFrame(const Avatar& avatar) {
  AvatarFrame frame;
  for (const Part& part : avatar.parts)
    for (const MeshInstance& mesh : part.geometry.meshes)
      frame.meshes.push_back({&mesh, mesh.mesh.positions, mesh.mesh.normals});
  return frame;
}

void evaluate(const Avatar& avatar, AvatarFrame& frame) {
  if (frame.meshes.empty()) frame = restFrame(avatar);
  std::vector<bool> touched(frame.meshes.size(), false);
  for (std::size_t i = 0; i < frame.meshes.size(); ++i) {
    MeshFrame& m = frame.meshes[i];
    std::copy(m.instance->mesh.positions.begin(), m.instance->mesh.positions.end(), m.positions.begin());
  }
  for (const Part& part : avatar.parts) {
    for (const auto& deformer : part.motion.deformers) {
      for (std::size_t i = 0; i < frame.meshes.size(); ++i) {
        if (frame.meshes[i].instance->id != deformer->meshId()) continue;
        deformer->deform(frame.meshes[i].positions);
        touched[i] = true;
      }
    }
  }
  for (std::size_t i = 0; i < frame.meshes.size(); ++i) {
    MeshFrame& m = frame.meshes[i];
    if (touched[i]) updateNormals(frame, i);
    else std::copy(m.instance->mesh.normals.begin(), m.instance->mesh.normals.end(), m.normals.begin());
  }
}

}  // namespace avatara::model

namespace avatara::model {

void updateNormals(AvatarFrame& frame, std::size_t meshIndex) {
  MeshFrame& m = frame.meshes[meshIndex];
  geometry::computeVertexNormals(m.positions, m.instance->mesh.triangles, m.normals);
}

}  // namespace avatara::model
