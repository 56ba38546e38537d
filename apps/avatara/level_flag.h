// --lod, as the commands that draw take it: a level of detail by number or chosen by the
// avatar's size on screen.
#pragma once

#include <optional>
#include <string>

#include "apps/avatara/command_line.h"
#include "runtime/model/avatar.h"

namespace avatara::render {
struct Camera;
}

namespace avatara::cli {

FlagSpec levelFlag();

// Replaces `avatar` with the level --lod asks for (auto: the one model::LevelSelector picks for
// its height on screen through `camera` in an image `imageHeight` pixels high) and says on
// stderr which it drew. Without --lod the avatar stays whole. An exit code on a bad value or a
// failed simplification.
std::optional<int> useLevelOfDetail(const std::string& command, const Flags& flags, model::Avatar& avatar,
                                    const render::Camera& camera, float aspect, int imageHeight);

}  // namespace avatara::cli
