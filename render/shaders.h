// GLSL 3.30 sources of the avatar shader: Blinn–Phong with a wrapped diffuse for skin, a warm
// key light, a cool fill, a rim light from behind, hemispheric ambient, sRGB output.
#pragma once

namespace avatara::render::shaders {

extern const char* const kAvatarVertex;
extern const char* const kAvatarFragment;

}  // namespace avatara::render::shaders
