#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/model/avatar.h"

namespace avatara::render {

std::optional<CameraPreset> cameraPresetFromString(const std::string& text) {
  if (text == "face") return CameraPreset::Face;
  if (text == "bust") return CameraPreset::Bust;
  if (text == "body") return CameraPreset::Body;
  return std::nullopt;
}

const char* toString(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Face: return "face";
    case CameraPreset::Bust: return "bust";
    case CameraPreset::Body: return "body";
  }
  return "body";
}

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, glm::vec3(0.0f, 1.0f, 0.0f)); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(verticalFovDegrees), aspect, nearPlane, farPlane);
}

namespace {

// The box of the head: the avatar's "head" region if it has one, else the top eighth of the
// body (a standing adult's head is about an eighth of its height).
geometry::Aabb headBox(const model::Avatar& avatar) {
  const geometry::Aabb all = avatar.bounds();
  if (const model::Region* head = avatar.findRegion("head")) {
    if (const model::MeshInstance* mesh = avatar.findMesh(head->mesh)) {
      geometry::Aabb box;
      for (std::size_t i = 0; i < head->vertices.size(); ++i)
        if (head->weights[i] >= 0.5f) box.extend(mesh->mesh.positions[head->vertices[i]]);
      if (!box.empty()) return box;
    }
  }
  geometry::Aabb box = all;
  box.min.y = all.max.y - all.size().y / 8.0f;
  // Only the middle of the width: the arms of an A-pose do not reach that high.
  const float half = all.size().y / 16.0f;
  box.min.x = std::max(box.min.x, all.center().x - half);
  box.max.x = std::min(box.max.x, all.center().x + half);
  return box;
}

}  // namespace

float projectedHeight(const Camera& camera, const geometry::Aabb& box, float aspect, int imageHeight) {
  if (box.empty()) return 0.0f;
  const glm::mat4 clip = camera.projection(aspect) * camera.view();
  float low = std::numeric_limits<float>::max(), high = std::numeric_limits<float>::lowest();
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec4 c = clip * glm::vec4(box.corner(corner), 1.0f);
    // A corner behind the eye has no place on the screen; the near plane is close enough.
    const float w = std::max(c.w, camera.nearPlane);
    low = std::min(low, c.y / w);
    high = std::max(high, c.y / w);
  }
  return (high - low) * 0.5f * float(imageHeight);
}

std::optional<PixelRect> screenRect(const Camera& camera, const geometry::Aabb& box, int width, int height, int margin) {
  if (box.empty()) return PixelRect{};
  const glm::mat4 clip = camera.projection(float(width) / float(height)) * camera.view();
  glm::vec2 low(std::numeric_limits<float>::max()), high(std::numeric_limits<float>::lowest());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec4 c = clip * glm::vec4(box.corner(corner), 1.0f);
    if (c.w < camera.nearPlane) return std::nullopt;
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    low = glm::min(low, ndc);
    high = glm::max(high, ndc);
  }
  const auto pixel = [](float ndc, int size) { return (ndc * 0.5f + 0.5f) * float(size); };
  // Far outside the image the floats would overflow an int: clamp before converting.
  const auto clamped = [](float x, int size) { return int(std::clamp(x, -1.0f, float(size) + 1.0f)); };
  PixelRect rect{clamped(std::floor(pixel(low.x, width)) - float(margin), width),
                 clamped(std::floor(pixel(low.y, height)) - float(margin), height),
                 clamped(std::ceil(pixel(high.x, width)) + float(margin), width),
                 clamped(std::ceil(pixel(high.y, height)) + float(margin), height)};
  rect.x0 = std::max(rect.x0, 0), rect.y0 = std::max(rect.y0, 0);
  rect.x1 = std::min(rect.x1, width), rect.y1 = std::min(rect.y1, height);
  return rect;
}

Camera frameAvatar(const model::Avatar& avatar, CameraPreset preset, float aspect) {
  const geometry::Aabb all = avatar.bounds();
  const geometry::Aabb head = headBox(avatar);
  geometry::Aabb subject;
  float margin = 1.1f;
  switch (preset) {
    case CameraPreset::Face:
      subject = head;
      margin = 1.15f;
      break;
    case CameraPreset::Bust: {
      // Head and shoulders: from the crown to about one head height below the chin.
      subject = head;
      subject.min.y = head.min.y - 0.9f * head.size().y;
      const float halfWidth = 1.2f * head.size().x;
      subject.min.x = head.center().x - halfWidth;
      subject.max.x = head.center().x + halfWidth;
      break;
    }
    case CameraPreset::Body:
      subject = all;
      margin = 1.08f;
      break;
  }

  Camera camera = frameBox(subject, aspect, margin);
  // Depth range around the whole avatar, so a hand raised in front of the face is not clipped.
  camera.nearPlane = std::max(0.8f * (camera.eye.z - all.max.z), 0.02f * glm::length(camera.eye - camera.target));
  camera.farPlane = (camera.eye.z - all.min.z) * 1.2f + 0.01f;
  return camera;
}

Camera frameBox(const geometry::Aabb& subject, float aspect, float margin) {
  Camera camera;
  const glm::vec3 center = subject.center();
  const glm::vec3 size = subject.size();
  const float tanHalf = std::tan(glm::radians(camera.verticalFovDegrees) * 0.5f);
  const float fitHeight = 0.5f * size.y * margin / tanHalf;
  const float fitWidth = 0.5f * size.x * margin / (tanHalf * std::max(aspect, 1e-3f));
  const float distance = std::max(fitHeight, fitWidth) + 0.5f * size.z;
  camera.target = center;
  camera.eye = center + glm::vec3(0.0f, 0.0f, distance);
  camera.nearPlane = std::max(0.5f * (distance - 0.5f * size.z), 0.01f * distance);
  camera.farPlane = distance + size.z + 0.01f;
  return camera;
}

Camera orbit(const Camera& camera, float degrees) {
  Camera turned = camera;
  const glm::vec3 offset = camera.eye - camera.target;
  const float a = glm::radians(degrees);
  // A rotation about +y; the framing cameras look down −z, so this is the old formula for them.
  turned.eye = camera.target + glm::vec3(offset.x * std::cos(a) + offset.z * std::sin(a), offset.y,
                                         -offset.x * std::sin(a) + offset.z * std::cos(a));
  return turned;
}

}  // namespace avatara::render
