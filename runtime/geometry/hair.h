// Hair grown from a scalp: strands rooted at points spread over a region of the skin (by area
// and the region's weight, seeded), combed back and down along the head — kept off it by a
// sphere fitted to the roots — and falling under their own weight where they leave it,
// tessellated to ribbons: two vertices a point, the ribbon lying flat on the head the way a lock
// of hair does. The paper's "hair modeled with polygons or
// splines". Each vertex knows how far along its strand it is (0 at the root, 1 at the tip), so
// a mass-spring model can hold the roots static and simulate the rest.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/geometry/mesh.h"

namespace avatara::geometry {

struct HairStyle {
  int strands = 1200;
  int segments = 6;           // points per strand = segments + 1
  float length = 0.10f;       // metres, root to tip (varied ±25 % per strand)
  float width = 0.006f;       // of a ribbon
  float droop = 0.35f;        // how much each segment turns toward gravity (0 stiff .. 1 limp)
  float comb[3] = {0.0f, -0.5f, -1.0f};  // the way the hair is combed (back and a little down)
  float lift = 0.004f;        // the root stands this far off the skin
  std::uint32_t seed = 1;
};

struct Hair {
  Mesh mesh;
  std::vector<float> along;                    // per vertex: 0 at the root .. 1 at the tip
};

// `weights[v]` is the scalp region's weight of skin vertex v (0 outside); strands root on
// triangles in proportion to their area times their corners' mean weight.
Hair growHair(const Mesh& skin, const std::vector<float>& weights, const HairStyle& style);

}  // namespace avatara::geometry
