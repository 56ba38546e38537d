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

void resetToRest(const Avatar& avatar, AvatarFrame& frame) {
  if (frame.meshes.empty()) frame = restFrame(avatar);
  for (MeshFrame& m : frame.meshes) {
    std::copy(m.instance->mesh.positions.begin(), m.instance->mesh.positions.end(), m.positions.begin());
    std::copy(m.instance->mesh.normals.begin(), m.instance->mesh.normals.end(), m.normals.begin());
  }
}

}  // namespace avatara::model

namespace avatara::model {

void updateNormals(AvatarFrame& frame, std::size_t meshIndex) {
  MeshFrame& m = frame.meshes[meshIndex];
  geometry::computeVertexNormals(m.positions, m.instance->mesh.triangles, m.normals);
}

}  // namespace avatara::model
