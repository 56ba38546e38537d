// Camera presets that frame an avatar the way an animator looks at it: the face, the bust
// (head and shoulders) and the whole body, from the front, derived from the avatar's bounds,
// its head region and its landmarks so that they fit any avatar, not only the sample.
#pragma once

#include <optional>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/geometry/aabb.h"
#include "runtime/fwd.h"

namespace avatara::render {

enum class CameraPreset { Face, Bust, Body };
std::optional<CameraPreset> cameraPresetFromString(const std::string& text);
const char* toString(CameraPreset preset);

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 1.0f};
  glm::vec3 target{0.0f};
  float verticalFovDegrees = 25.0f;
  float nearPlane = 0.01f;
  float farPlane = 100.0f;

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

// How many pixels tall `box` appears in an image `imageHeight` pixels high seen through the
// camera: the vertical extent of its projected corners, whether or not all of it is in the
// frame (a face close-up sees the avatar many times the image's height). What picks a level of
// detail (model::LevelSelector).
float projectedHeight(const Camera& camera, const geometry::Aabb& box, float aspect, int imageHeight);

// The pixels `box` may cover in a width × height image seen through the camera, as a rectangle
// [x0, x1) × [y0, y1) in OpenGL's window coordinates (rows from the bottom), grown by `margin`
// pixels and clipped to the image; nullopt when the box reaches behind the eye (it may then
// cover any pixel). An empty rectangle when it is wholly outside the image.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};
std::optional<PixelRect> screenRect(const Camera& camera, const geometry::Aabb& box, int width, int height, int margin);

// Frames `preset` for an image of the given aspect ratio (width / height).
Camera frameAvatar(const model::Avatar& avatar, CameraPreset preset, float aspect);

// A front view that fits a box (a whole performance's extent), with a margin.
Camera frameBox(const geometry::Aabb& box, float aspect, float margin = 1.08f);

// The same camera moved about the vertical through its target, `degrees` toward the avatar's
// left, at the same distance: a side view of the same framing.
Camera orbit(const Camera& camera, float degrees);

}  // namespace avatara::render
