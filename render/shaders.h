// GLSL 3.30 sources of the avatar shader: Blinn–Phong with a wrapped diffuse for skin, a warm
// key light, a cool fill, a rim light from behind, hemispheric ambient, sRGB output.
#pragma once

#include <string>

namespace avatara::render::shaders {

extern const char* const kAvatarVertex;
struct FragmentVariant {
  bool textured = false;     // samples the material's texture at the mesh's UVs
  bool cutout = false;       // texels of alpha < 0.5 are discarded but for the key light's glint
                             // (the cornea); without, the shader never discards
  bool vertexPaint = false;  // paint per vertex: regions of listed or painted vertices, overlays
  auto operator<=>(const FragmentVariant&) const = default;
};
// `paintRegions` is the GLSL of `vec3 paintRegions(vec3 albedo)` (render/region_paint.h,
// paintShader).
std::string avatarFragment(const FragmentVariant& variant, const std::string& paintRegions);

// A triangle over the whole viewport from gl_VertexID alone (no vertex buffer), with vUv.
extern const char* const kFullScreenVertex;
// Antialiasing after the fact (the short form of Lottes' FXAA): the luma gradient of the
// single-sampled picture `uPicture` gives each pixel's edge direction, and the picture is
// averaged along it where the average stays within the neighbourhood's luma.
extern const char* const kPostAntialiasFragment;

}  // namespace avatara::render::shaders
