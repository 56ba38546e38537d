// The camera of a picture as JSON ({eye, target, fov, near, far}), so that another renderer —
// three.js showing an export — can look from the same place (tests/web/screenshot.mjs).
#pragma once

#include <string>

#include "runtime/core/result.h"

namespace avatara::render {
struct Camera;
}

namespace avatara::cli {

Status writeCameraFile(const render::Camera& camera, const std::string& file);

}  // namespace avatara::cli
