// One evaluated frame of an avatar: the deformed positions and normals of every mesh, in the
// order the avatar lists them (parts, then their meshes). The renderer draws it; the player
// refills it each frame without reallocating.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "runtime/model/avatar.h"

namespace avatara::model {

struct MeshFrame {
  const MeshInstance* instance = nullptr;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

struct AvatarFrame {
  std::vector<MeshFrame> meshes;
};

// A frame holding the rest pose.
AvatarFrame restFrame(const Avatar& avatar);

// Puts the rest pose back into `frame` (made from `avatar`), keeping its storage: where every
// frame's evaluation starts (face, then skinning; player/avatar_evaluator.h).
void resetToRest(const Avatar& avatar, AvatarFrame& frame);

// Recomputes the normals of one mesh of the frame from its current positions.
void updateNormals(AvatarFrame& frame, std::size_t meshIndex);

}  // namespace avatara::model
