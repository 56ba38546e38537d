// Ambient occlusion for an export, as Avatara's renderer bakes it on the GPU
// (render/occlusion_bake.h), here by casting rays on the CPU: per vertex, the cosine-weighted
// share of directions from which it is seen at rest. The inside of the mouth and the lids' folds
// come out dark, so they stay dark in a player when the jaw or a lid reveals them.
#pragma once

#include <vector>

#include "runtime/fwd.h"

namespace avatara::gltf {

// Exposure per mesh and vertex (1 = open sky), for the vertices inside the avatar's "head"
// region's box (everywhere, without one); 1 elsewhere. The eyeballs are not occluders: their
// cornea is transparent.
std::vector<std::vector<float>> bakeExposure(const model::Avatar& avatar, int directions = 48);

// What the renderer multiplies a surface's colour by for an exposure and a material's
// occlusion strength (render/shaders.cpp).
float occlusionFactor(float exposure, float strength);

}  // namespace avatara::gltf
