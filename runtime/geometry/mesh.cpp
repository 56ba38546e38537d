#include "runtime/geometry/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

namespace avatara::geometry {

std::vector<float> vertexAreas(std::span<const glm::vec3> positions, std::span<const Triangle> triangles) {
  std::vector<float> area(positions.size(), 0.0f);
  for (const Triangle& t : triangles) {
    if (t[0] >= positions.size() || t[1] >= positions.size() || t[2] >= positions.size()) continue;
    const float a = 0.5f * glm::length(glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]));
    for (std::uint32_t v : t) area[v] += a / 3.0f;
  }
  return area;
}

float weightedMedian(std::vector<std::pair<float, float>>& valuesAndWeights) {
  std::sort(valuesAndWeights.begin(), valuesAndWeights.end());
  float total = 0.0f;
  for (const auto& [value, weight] : valuesAndWeights) total += weight;
  float below = 0.0f;
  for (const auto& [value, weight] : valuesAndWeights)
    if ((below += weight) >= 0.5f * total) return value;
  return valuesAndWeights.empty() ? 0.0f : valuesAndWeights.back().first;
}

void computeVertexNormals(const std::vector<glm::vec3>& positions,
                          const std::vector<Triangle>& triangles, std::vector<glm::vec3>& normals) {
  normals.assign(positions.size(), glm::vec3(0.0f));
  for (const Triangle& t : triangles) {
    const glm::vec3& a = positions[t[0]];
    const glm::vec3 n = glm::cross(positions[t[1]] - a, positions[t[2]] - a);
    normals[t[0]] += n;
    normals[t[1]] += n;
    normals[t[2]] += n;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

std::string validate(const Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (mesh.normals.size() != n) return "normals and positions differ in number";
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t i : t)
      if (i >= n) return "a triangle refers to vertex " + std::to_string(i) + " of " + std::to_string(n);
  if (!mesh.cornerUvs.empty() && mesh.cornerUvs.size() != 3 * mesh.triangles.size())
    return "texture coordinates are not one per triangle corner";
  for (const glm::vec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "a vertex position is not a finite number";
  return {};
}

std::string meshSignature(const Mesh& mesh) {
  std::uint64_t hash = 1469598103934665603ull;
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t)
      for (int byte = 0; byte < 4; ++byte) {
        hash ^= (v >> (8 * byte)) & 0xffu;
        hash *= 1099511628211ull;
      }
  char text[64];
  std::snprintf(text, sizeof text, "%zuv%zut-%016llx", mesh.vertexCount(), mesh.triangleCount(),
                static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace avatara::geometry
