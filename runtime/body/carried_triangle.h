// A skin triangle and the bones that carry it: its corners' weights summed, the strongest four
// kept. Linear blending can turn a triangle inside out only where its corners are blended
// between joints; whether it has is its posed normal against its rest normal carried by those
// bones. The crease corrective (body::FoldRelaxation) and the per-frame measure
// (player::PerformanceMetrics::invertedTriangles) ask the same question, so they share this.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/geometry/mesh.h"

namespace avatara::body {

struct SkinWeights;

struct CarriedTriangle {
  geometry::Triangle corners{};
  glm::vec3 restNormal{0.0f};       // unit
  std::array<std::uint16_t, 4> joints{};
  std::array<float, 4> weights{};   // summing to 1; unused ones 0
  float strongest = 1.0f;           // the first bone's share of all the corners' weight
};

// Nothing for a triangle under a tenth of a square millimetre (no normal worth comparing).
std::optional<CarriedTriangle> carryTriangle(const SkinWeights& weights, std::span<const glm::vec3> rest,
                                             const geometry::Triangle& corners);

// The rest normal turned by the triangle's bones, blended by their weights (not unit).
glm::vec3 expectedNormal(const CarriedTriangle& t, std::span<const glm::mat4> skinning);

// `skinning`: the skinning matrices (joint · inverse bind); `positions`: the posed mesh.
bool insideOut(const CarriedTriangle& t, std::span<const glm::mat4> skinning, std::span<const glm::vec3> positions);

}  // namespace avatara::body
