// A scarf wound once round the neck with its two ends hanging down the chest, made from the
// body it is worn on: the band's points are found on the neck by rays toward its axis, the ends'
// points on the chest by rays from the front, each stood off the skin by an offset. Every vertex
// remembers the body vertex that carries it (its skin weights move the scarf with the body: the
// band's nearest, and for an end the one under its top, from which it hangs) and how
// far down an end it is (0 on the band and at the top of an end, 1 at its hem), so a mass-spring
// model can hold the band and the ends' tops static and let the rest swing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/core/result.h"
#include "runtime/geometry/mesh.h"

namespace avatara::geometry {

struct ScarfStyle {
  glm::vec3 neck{0.0f, 1.40f, 0.02f};  // a point on the neck's axis, at the middle of the band
  float height = 0.045f;               // of the band
  float offset = 0.012f;               // off the skin
  int around = 28;                     // points round the band
  float length = 0.32f;                // of each end, from the band's lower edge
  float width = 0.07f;                 // of each end
  float spread = 0.03f;                // each end's centre this far either side of the middle
  int rows = 12, columns = 4;          // points down and across an end
};

struct Scarf {
  Mesh mesh;
  std::vector<float> along;              // per vertex: 0 on the band .. 1 at an end's hem
  std::vector<std::uint32_t> source;     // per vertex: the body's vertex that carries it
};

// Fails, saying which, when a ray finds no body: the neck point is not inside the neck, or an
// end would hang past the body.
Result<Scarf> wrapScarf(const Mesh& body, const ScarfStyle& style);

}  // namespace avatara::geometry
