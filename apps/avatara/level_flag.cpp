#include "apps/avatara/level_flag.h"

#include <cstdio>
#include <iostream>

#include "plugins/openmesh/levels_of_detail.h"
#include "render/camera.h"
#include "runtime/model/level_of_detail.h"

namespace avatara::cli {

FlagSpec levelFlag() {
  return {"lod", "N|auto",
          "level of detail: 0 whole (default), 1, 2, 3 keep 50, 25, 10 % of the triangles; auto picks by the "
          "avatar's height on screen"};
}

std::optional<int> useLevelOfDetail(const std::string& command, const Flags& flags, model::Avatar& avatar,
                                    const render::Camera& camera, float aspect, int imageHeight) {
  const auto text = flags.get("lod");
  if (!text) return std::nullopt;
  std::size_t level = 0;
  const auto last = model::kLevelShares.size() - 1;
  if (*text == "auto") {
    const float height = render::projectedHeight(camera, avatar.bounds(), aspect, imageHeight);
    level = model::LevelSelector().select(height);
    std::fprintf(stderr, "%s: the avatar stands %.0f px tall on screen: level %zu\n", command.c_str(), double(height), level);
  } else if (!parseNumber(*text, level) || level > last) {
    return usageError(command, "--lod must be auto or a level 0.." + std::to_string(last) + ", got '" + *text + "'");
  }
  if (level == 0) return std::nullopt;
  auto made = plugins::makeLevel(avatar, model::kLevelShares[level]);
  if (!made) return fail(command, made.error().message);
  std::fprintf(stderr, "%s: level of detail %zu: %zu of %zu triangles\n", command.c_str(), level,
               made->triangleCount(), avatar.triangleCount());
  avatar = std::move(made).value();
  return std::nullopt;
}

}  // namespace avatara::cli
