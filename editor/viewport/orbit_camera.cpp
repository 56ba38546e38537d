#include "editor/viewport/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/core/angles.h"

namespace avatara::editor {

OrbitCamera OrbitCamera::from(const render::Camera& camera) {
  OrbitCamera orbit;
  orbit.target = camera.target;
  const glm::vec3 offset = camera.eye - camera.target;
  orbit.distance = std::max(glm::length(offset), 1e-3f);
  const glm::vec3 d = offset / orbit.distance;
  orbit.pitchDegrees = degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f)));
  orbit.yawDegrees = degrees(std::atan2(d.x, d.z));
  orbit.verticalFovDegrees = camera.verticalFovDegrees;
  return orbit;
}

glm::vec3 OrbitCamera::eye() const {
  const float yaw = radians(yawDegrees), pitch = radians(pitchDegrees);
  const glm::vec3 direction{std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
  return target + distance * direction;
}

glm::vec3 OrbitCamera::right() const {
  const float yaw = radians(yawDegrees);
  return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}

glm::vec3 OrbitCamera::up() const { return glm::normalize(glm::cross(right(), target - eye())); }

render::Camera OrbitCamera::camera() const {
  render::Camera c;
  c.eye = eye();
  c.target = target;
  c.verticalFovDegrees = verticalFovDegrees;
  c.nearPlane = std::max(0.002f, distance * 0.02f);
  c.farPlane = distance * 20.0f + 10.0f;
  return c;
}

void OrbitCamera::orbit(float yawDelta, float pitchDelta) {
  yawDegrees = std::fmod(yawDegrees + yawDelta, 360.0f);
  pitchDegrees = std::clamp(pitchDegrees + pitchDelta, -89.0f, 89.0f);
}

void OrbitCamera::pan(float rightAmount, float upAmount) { target += right() * rightAmount + up() * upAmount; }

void OrbitCamera::zoom(float factor) { distance = std::clamp(distance / factor, 0.02f, 50.0f); }

}  // namespace avatara::editor
