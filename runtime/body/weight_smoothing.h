// Smoothing skin weights over the surface by heat diffusion: each joint's weight field w is
// replaced by the solution of (I + t·L)·w' = w, L the mesh's graph Laplacian, solved once with
// Eigen's sparse Cholesky for all joints. Envelopes give sharp seams where one link's capsule
// ends (the top of the shoulder); diffusion spreads them over the skin, which also keeps
// weights from jumping across a gap the envelopes bridge in space but the surface does not.
#pragma once

#include <span>

#include "runtime/body/skin_weights.h"
#include "runtime/geometry/mesh.h"

namespace avatara::body {

// `steps` is the diffusion time t in units of one edge: about how many rings of neighbours a
// weight spreads over.
SkinWeights diffuseWeights(const SkinWeights& weights, std::span<const geometry::Triangle> triangles,
                           std::size_t vertexCount, float steps);

}  // namespace avatara::body
