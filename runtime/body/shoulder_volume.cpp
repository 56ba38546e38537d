#include "runtime/body/shoulder_volume.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "runtime/body/shoulder_rhythm.h"
#include "runtime/body/skin_weights.h"
#include "runtime/geometry/cone_volume.h"

namespace avatara::body {

namespace {

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Metres either side of the plane through the bone (and the vertical) over which a vertex goes
// from the armpit's share of the muscle step to the deltoid's.
constexpr float kHalfBlend = 0.02f;

}  // namespace

ShoulderVolume::ShoulderVolume(const ShoulderRhythm& shoulders, std::span<const glm::mat4> inverseBind,
                               std::span<const glm::vec3> rest, std::span<const geometry::Triangle> triangles,
                               const SkinWeights& weights)
    : triangles_(triangles) {
  std::vector<char> near(rest.size());
  for (int s = 0; s < 2; ++s) {
    const int clavicle = shoulders.clavicle(s), upperArm = shoulders.upperArm(s);
    if (clavicle < 0 || upperArm < 0 || std::size_t(upperArm) >= inverseBind.size()) continue;
    Side& side = sides_[std::size_t(s)];
    side.joint = upperArm;
    const glm::vec3 centre(glm::inverse(inverseBind[std::size_t(upperArm)])[3]);
    // Over the bone and under it, not over the joint's height and under it: the deltoid runs
    // down the outside of an arm held out and down (the A of the mesh's pose) below the
    // joint's height, and split by height its loss in an arm raised forward overhead (CMU 01_03)
    // was outweighed by the skin it shares a half with over the girdle, bunched up by the arm.
    const glm::vec3 along = shoulders.restArmDirection(s);
    const glm::vec3 up = std::abs(along.y) < 0.99f ? glm::normalize(glm::vec3(0, 1, 0) - along.y * along) : glm::vec3(0, 1, 0);
    for (std::size_t k = 0; k < weights.batches.size(); ++k) {
      const SkinWeights::Batch& batch = weights.batches[k];
      const std::size_t n = k + 1;
      for (std::size_t i = 0; i < batch.vertices.size(); ++i) {
        const std::uint32_t v = batch.vertices[i];
        if (v >= rest.size()) continue;
        const float distance = glm::distance(rest[v], centre);
        if (distance >= kReach || distance < 1e-4f) continue;
        // The share of the vertex the shoulder carries: wholly corrected from half its weight on
        // the girdle or the arm; the chest, the neck and the back, which they do not move, not at all.
        float carried = 0.0f;
        for (std::size_t j = 0; j < n; ++j) {
          const int joint = batch.joints[i * n + j];
          if (joint == clavicle || joint == upperArm) carried += batch.weights[i * n + j];
        }
        const float weight = smoothstep(0.0f, 0.5f, carried) * (1.0f - smoothstep(kFull, kReach, distance));
        if (weight <= 1e-3f) continue;
        side.vertices.push_back({v, distance, weight, smoothstep(-kHalfBlend, kHalfBlend, glm::dot(rest[v] - centre, up))});
      }
    }
    std::sort(side.vertices.begin(), side.vertices.end(), [](const Vertex& a, const Vertex& b) { return a.index < b.index; });
    std::fill(near.begin(), near.end(), 0);
    for (const Vertex& v : side.vertices) near[v.index] = 1;
    for (std::uint32_t t = 0; t < triangles.size(); ++t) {
      const auto& tri = triangles[t];
      if (!std::all_of(tri.begin(), tri.end(), [&](std::uint32_t v) { return v < near.size() && near[v]; })) continue;
      const float height = glm::dot((rest[tri[0]] + rest[tri[1]] + rest[tri[2]]) / 3.0f - centre, up);
      side.patch[height > 0.0f ? 0 : 1].push_back(t);
    }
    for (int half = 0; half < 2; ++half) side.restVolume[std::size_t(half)] = geometry::coneVolume(rest, triangles, side.patch[std::size_t(half)], centre);
  }
}

void ShoulderVolume::apply(std::span<const glm::mat4> joints, std::span<glm::vec3> positions) const {
  for (const Side& side : sides_) {
    if (side.joint < 0 || std::size_t(side.joint) >= joints.size() || side.vertices.empty()) continue;
    if (side.vertices.back().index >= positions.size()) continue;
    const glm::vec3 centre(joints[std::size_t(side.joint)][3]);
    // 1. The humeral head: nothing nearer the joint than at rest (beyond rounding).
    for (const Vertex& v : side.vertices) {
      glm::vec3& p = positions[v.index];
      const glm::vec3 out = p - centre;
      const float distance = glm::length(out);
      if (distance >= v.rest - 1e-6f || distance < 1e-6f) continue;
      p = centre + out * ((distance + v.weight * (v.rest - distance)) / distance);
    }
    // 2. The muscle: a radial scale s restores a half's volume as s³ does, at most kMostSwell in
    //    all. One half's swell moves the vertices blended across into the other, and a vertex
    //    the shoulder carries only partly moves less than the scale, so it is repeated: until
    //    each half is within kRestored of its rest volume, at most kSwellSteps times.
    std::array<float, 2> swollen{};
    for (int step = 0; step < kSwellSteps; ++step) {
      std::array<float, 2> swell{};
      for (std::size_t half = 0; half < 2; ++half) {
        if (side.restVolume[half] <= 0.0) continue;
        const double now = geometry::coneVolume(positions, triangles_, side.patch[half], centre);
        if (now <= 0.0 || now >= side.restVolume[half] * (1.0 - kRestored)) continue;
        swell[half] = std::max(0.0f, std::min(kMostSwell - swollen[half], float(std::cbrt(side.restVolume[half] / now)) - 1.0f));
        swollen[half] += swell[half];
      }
      if (swell[0] <= 0.0f && swell[1] <= 0.0f) break;
      for (const Vertex& v : side.vertices) {
        const float s = v.weight * (v.above * swell[0] + (1.0f - v.above) * swell[1]);
        if (s > 0.0f) positions[v.index] = centre + (positions[v.index] - centre) * (1.0f + s);
      }
    }
  }
}

}  // namespace avatara::body
