#include "runtime/geometry/hair.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace avatara::geometry {

Hair growHair(const Mesh& skin, const std::vector<float>& weights, const HairStyle& style) {
  Hair hair;
  hair.mesh.name = "hair";
  // Where roots may go: triangles by area × weight, as a cumulative table to sample from.
  std::vector<double> cumulative;
  std::vector<std::size_t> candidates;
  double total = 0.0;
  for (std::size_t t = 0; t < skin.triangles.size(); ++t) {
    const Triangle& tri = skin.triangles[t];
    const float w = (weights[tri[0]] + weights[tri[1]] + weights[tri[2]]) / 3.0f;
    if (w <= 0.0f) continue;
    const glm::vec3 a = skin.positions[tri[0]], b = skin.positions[tri[1]], c = skin.positions[tri[2]];
    const double area = 0.5 * double(glm::length(glm::cross(b - a, c - a)));
    if (area <= 0.0) continue;
    total += area * double(w);
    cumulative.push_back(total);
    candidates.push_back(t);
  }
  if (candidates.empty() || style.strands <= 0 || style.segments <= 0) return hair;
  std::mt19937 random(style.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int points = style.segments + 1;
  const glm::vec3 down(0.0f, -1.0f, 0.0f);
  const glm::vec3 comb = glm::normalize(glm::vec3(style.comb[0], style.comb[1], style.comb[2]));
  struct Root {
    glm::vec3 p, n;
  };
  std::vector<Root> roots;
  for (int s = 0; s < style.strands; ++s) {
    const double pick = unit(random) * total;
    const std::size_t k = std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    const Triangle& tri = skin.triangles[candidates[std::min(k, candidates.size() - 1)]];
    double u = unit(random), v = unit(random);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const glm::vec3 a = skin.positions[tri[0]], b = skin.positions[tri[1]], c = skin.positions[tri[2]];
    glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
    const glm::vec3 vertexNormal =
        skin.normals.empty() ? normal : glm::normalize(skin.normals[tri[0]] + skin.normals[tri[1]] + skin.normals[tri[2]]);
    if (glm::dot(normal, vertexNormal) < 0.0f) normal = -normal;
    roots.push_back({a + float(u) * (b - a) + float(v) * (c - a), normal});
  }
  // The sphere nearest the roots (least squares: |p|² = 2 p·c + k): what the hair lies along.
  glm::dmat4 ata(0.0);
  glm::dvec4 atb(0.0);
  for (const Root& r : roots) {
    const glm::dvec4 row(2.0 * r.p.x, 2.0 * r.p.y, 2.0 * r.p.z, 1.0);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) ata[j][i] += row[i] * row[j];
    atb += row * double(glm::dot(r.p, r.p));
  }
  const glm::dvec4 fit = glm::inverse(ata) * atb;
  const glm::vec3 centre(float(fit.x), float(fit.y), float(fit.z));
  const bool sphere = std::isfinite(centre.x) && std::isfinite(centre.y) && std::isfinite(centre.z);
  for (std::size_t s = 0; s < roots.size(); ++s) {
    const glm::vec3 root = roots[s].p, normal = roots[s].n;
    const float length = style.length * float(0.75 + 0.5 * unit(random));
    const float step = length / float(style.segments);
    // Along the scalp the way it is combed, a little off it.
    glm::vec3 direction = comb - normal * glm::dot(comb, normal);
    direction = glm::length(direction) > 1e-4f ? glm::normalize(direction + normal * 0.08f) : normal;
    const float hug = (sphere ? glm::distance(root, centre) : 0.0f) + style.lift;
    glm::vec3 across = glm::cross(normal, direction);
    if (glm::length(across) < 1e-4f) across = glm::cross(normal, glm::vec3(1, 0, 0));
    across = glm::normalize(across) * (0.5f * style.width * float(0.8 + 0.4 * unit(random)));
    glm::vec3 p = root + normal * style.lift;
    const std::uint32_t first = std::uint32_t(hair.mesh.positions.size());
    for (int i = 0; i < points; ++i) {
      // To a point where it leaves the scalp (a broad root reads as a flat card at the hairline),
      // widest a segment out, to a point at the tip (a blunt end reads as a cut card).
      const float taper = i == 0 ? 0.05f : 1.0f - 0.92f * float(i - 1) / float(std::max(1, style.segments - 1));
      hair.mesh.positions.push_back(p - across * taper);
      hair.mesh.positions.push_back(p + across * taper);
      hair.along.insert(hair.along.end(), 2, float(i) / float(style.segments));
      // The next segment turns toward gravity, and stays off the head.
      direction = glm::normalize(glm::mix(direction, down, style.droop * float(i + 1) / float(points)));
      p += direction * step;
      if (sphere && glm::distance(p, centre) < hug) p = centre + glm::normalize(p - centre) * hug;
    }
    for (int i = 0; i < style.segments; ++i) {
      const std::uint32_t l0 = first + std::uint32_t(2 * i), r0 = l0 + 1, l1 = l0 + 2, r1 = l0 + 3;
      hair.mesh.triangles.push_back({l0, r0, r1});
      hair.mesh.triangles.push_back({l0, r1, l1});
    }
  }
  computeVertexNormals(hair.mesh.positions, hair.mesh.triangles, hair.mesh.normals);
  hair.mesh.sourceFaceCount = hair.mesh.triangles.size();
  return hair;
}

}  // namespace avatara::geometry
