// The render model's surface description. Shading is Blinn–Phong with a wrapped diffuse term
// (light bleeding past the terminator, the cheap stand-in for skin's subsurface scattering).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace avatara::model {

// An image the renderer decodes: either a file on disk or bytes embedded in a mesh file (a
// .zae archive carries its textures inside). The runtime does not decode images.
struct TextureImage {
  std::string name;
  std::filesystem::path file;                // set when the image is a file
  std::vector<std::uint8_t> encoded;         // set when embedded (PNG, JPEG, ... bytes)
  std::string formatHint;                    // "png", "jpg", ... for embedded data

  bool empty() const { return file.empty() && encoded.empty(); }
};

struct Material {
  std::string id;
  glm::vec3 diffuse{0.8f};
  glm::vec3 specular{0.2f};
  float shininess = 32.0f;  // Blinn–Phong exponent
  float wrap = 0.0f;        // 0 = Lambert; skin looks right around 0.3–0.5
  float occlusion = 1.0f;   // how far baked ambient occlusion darkens it (teeth inside a mouth: less)
  TextureImage diffuseMap;
  // A colour grade of the texture: its hue turned by this many degrees, its saturation scaled
  // (a file's red-brown iris to a human brown: hue 20, saturation 0.75). The identity by default.
  float hue = 0.0f;
  float saturation = 1.0f;
};

}  // namespace avatara::model
