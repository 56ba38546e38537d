// The viewport's camera as an animator drives it: turned about a target (yaw about the vertical,
// pitch toward it), at a distance, panned in the view plane, zoomed by distance. Presets start
// from the same framings the command line renders (render::frameAvatar).
#pragma once

#include <glm/vec3.hpp>

#include "render/camera.h"

namespace avatara::editor {

enum class ViewPreset { Face, Bust, Body, Left, Right };

struct OrbitCamera {
  glm::vec3 target{0.0f};
  float yawDegrees = 0.0f;    // 0: looking at the avatar's front (down −z); positive turns toward its left
  float pitchDegrees = 0.0f;  // positive looks down on it
  float distance = 1.0f;
  float verticalFovDegrees = 25.0f;

  static OrbitCamera from(const render::Camera& camera);
  render::Camera camera() const;
  glm::vec3 eye() const;
  glm::vec3 right() const;  // unit, in the view plane
  glm::vec3 up() const;     // unit, in the view plane

  void orbit(float yawDelta, float pitchDelta);
  void pan(float rightAmount, float upAmount);  // in mesh units
  void zoom(float factor);                      // > 1 comes closer
};

}  // namespace avatara::editor
