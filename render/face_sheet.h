// Contact sheets of a face's knowledge bases: every expression (neutral first) or every viseme
// of the paper's Table 1, posed on the avatar, rendered and labelled — for looking at them all
// at once (`avatara face --sheet`, the README's pictures, the editor).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "render/camera.h"
#include "render/image.h"
#include "runtime/core/result.h"
#include "runtime/fwd.h"

namespace avatara::render {

class OffscreenRenderer;

enum class FaceSheet { Expressions, Visemes };
std::optional<FaceSheet> faceSheetFromString(const std::string& text);

// Each cell at the renderer's size; `progress` is told (done, total) after each.
Result<Image> drawFaceSheet(OffscreenRenderer& renderer, const model::Avatar& avatar, const face::FaceModel& face, FaceSheet sheet,
                            const Camera& camera, const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace avatara::render
