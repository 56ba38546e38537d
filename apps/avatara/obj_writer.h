// Writes an evaluated avatar frame as one Wavefront OBJ: every mesh as an object ("o id"), in
// the avatar's order (body, eyes, then accessories), vertices in the mesh's own units and in
// its vertex order, normals, and triangles. Written atomically.
#pragma once

#include <filesystem>

#include "runtime/core/result.h"

namespace avatara::model {
struct Avatar;
struct AvatarFrame;
}  // namespace avatara::model

namespace avatara::cli {

Status writeObj(const model::Avatar& avatar, const model::AvatarFrame& frame, const std::filesystem::path& file);

}  // namespace avatara::cli
