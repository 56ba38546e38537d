// GLSL 3.30 sources of the avatar shader: Blinn–Phong with a wrapped diffuse for skin, a warm
// key light, a cool fill, a rim light from behind, hemispheric ambient, sRGB output.
#pragma once

#include <string>

namespace avatara::render::shaders {

extern const char* const kAvatarVertex;
// With `cutout`, texels of alpha < 0.5 are discarded but for the key light's glint (the
// cornea); without, the shader never discards. `paintRegions` is the GLSL of
// `vec3 paintRegions(vec3 albedo)` (render/region_paint.h, paintShader).
std::string avatarFragment(bool cutout, const std::string& paintRegions);

}  // namespace avatara::render::shaders
