// sRGB ↔ linear light, per channel (IEC 61966-2-1): Avatara's materials are written as they
// look, glTF's colour factors and vertex colours are linear, its colour textures sRGB.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

namespace avatara::gltf {

inline float linearFromSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
inline glm::vec3 linearFromSrgb(const glm::vec3& c) { return {linearFromSrgb(c.x), linearFromSrgb(c.y), linearFromSrgb(c.z)}; }

inline float srgbFromLinear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace avatara::gltf
