// Pictures an export carries that Avatara makes at draw time: the painted regions of a mesh
// (eyebrows, lips, the inside of the mouth), which the renderer evaluates per pixel, baked into
// a colour texture over the mesh's texture coordinates; and a texture with its material's colour
// grade (hue, saturation) applied. PNG in, PNG out, through stb (Debian's libstb).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/core/result.h"
#include "runtime/fwd.h"

namespace avatara::model {
struct MeshInstance;
}

namespace avatara::gltf {

// The mesh's base colour with each painted region laid over it, as a size × size sRGB PNG whose
// top row is texture coordinate v = 1 (glTF's v = 0); nothing if the mesh has no painted region
// or no texture coordinates.
std::optional<std::string> bakePaintTexture(const model::Avatar& avatar, const model::MeshInstance& mesh, int size);

// The same per vertex, in linear light, for a mesh without texture coordinates (what the
// renderer paints per pixel, here at the vertices' resolution); empty if nothing is painted.
std::vector<glm::vec3> paintVertexColours(const model::Avatar& avatar, const model::MeshInstance& mesh);

struct PreparedTexture {
  std::string png;
  bool cutout = false;  // some texels are transparent (a cornea over the iris): alpha-tested
};
// `encoded` (PNG, JPEG, …) as PNG with the grade applied (hue 0, saturation 1: unchanged); alpha
// is kept.
Result<PreparedTexture> prepareTexture(std::string_view encoded, float hueDegrees, float saturation);

}  // namespace avatara::gltf
