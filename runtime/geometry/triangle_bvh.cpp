#include "runtime/geometry/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace avatara::geometry {

namespace {

constexpr std::uint32_t kLeafSize = 4;

bool hitsBox(const Aabb& box, const glm::vec3& origin, const glm::vec3& inverse, float farthest) {
  const glm::vec3 t0 = (box.min - origin) * inverse, t1 = (box.max - origin) * inverse;
  const glm::vec3 lo = glm::min(t0, t1), hi = glm::max(t0, t1);
  const float enter = std::max({lo.x, lo.y, lo.z, 0.0f});
  const float leave = std::min({hi.x, hi.y, hi.z, farthest});
  return enter <= leave;
}

}  // namespace

void TriangleBvh::build(std::span<const glm::vec3> positions, std::span<const Triangle> triangles) {
  triangles_.assign(triangles.begin(), triangles.end());
  nodes_.clear();
  order_.resize(triangles.size());
  std::vector<glm::vec3> centroids(triangles.size());
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    order_[t] = t;
    const Triangle& tri = triangles[t];
    centroids[t] = (positions[tri[0]] + positions[tri[1]] + positions[tri[2]]) / 3.0f;
  }
  if (triangles.empty()) return;
  nodes_.reserve(2 * triangles.size() / kLeafSize + 1);
  buildNode(centroids, 0, static_cast<std::uint32_t>(triangles.size()));
  refit(positions);
}

// Median split on the widest axis of the centroids: a balanced tree, depth log2(n / 4).
std::uint32_t TriangleBvh::buildNode(std::span<const glm::vec3> centroids, std::uint32_t begin, std::uint32_t end) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  Aabb spread;
  for (std::uint32_t i = begin; i < end; ++i) spread.extend(centroids[order_[i]]);
  const glm::vec3 size = spread.size();
  const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
  buildNode(centroids, begin, middle);
  const std::uint32_t second = buildNode(centroids, middle, end);
  nodes_[index].first = second;
  return index;
}

Aabb TriangleBvh::triangleBox(std::uint32_t triangle, std::span<const glm::vec3> positions) const {
  Aabb box;
  for (std::uint32_t v : triangles_[triangle]) box.extend(positions[v]);
  return box;
}

void TriangleBvh::refit(std::span<const glm::vec3> positions) {
  // Children come after their parent in the array, so one backward pass sees them first.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    node.box = Aabb{};
    if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) node.box.extend(triangleBox(order_[k], positions));
    } else {
      node.box.extend(nodes_[i + 1].box);
      node.box.extend(nodes_[node.first].box);
    }
  }
}

std::optional<SurfaceHit> TriangleBvh::intersect(const Ray& ray, std::span<const glm::vec3> positions, float maxDistance) const {
  if (nodes_.empty() || ray.direction == glm::vec3(0.0f)) return std::nullopt;
  const glm::vec3 inverse = 1.0f / ray.direction;  // ±inf on an axis the ray is parallel to
  std::optional<SurfaceHit> best;
  float nearest = maxDistance;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t i = stack[--top];
    const Node& node = nodes_[i];
    if (!hitsBox(node.box, ray.origin, inverse, nearest)) continue;
    if (node.count == 0) {
      stack[top++] = node.first;
      stack[top++] = i + 1;
      continue;
    }
    for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
      // Möller–Trumbore.
      const std::uint32_t t = order_[k];
      const Triangle& tri = triangles_[t];
      const glm::vec3 a = positions[tri[0]], e1 = positions[tri[1]] - a, e2 = positions[tri[2]] - a;
      const glm::vec3 p = glm::cross(ray.direction, e2);
      const float det = glm::dot(e1, p);
      if (std::abs(det) < 1e-20f) continue;
      const float inv = 1.0f / det;
      const glm::vec3 s = ray.origin - a;
      const float u = glm::dot(s, p) * inv;
      if (u < 0.0f || u > 1.0f) continue;
      const glm::vec3 q = glm::cross(s, e1);
      const float v = glm::dot(ray.direction, q) * inv;
      if (v < 0.0f || u + v > 1.0f) continue;
      const float distance = glm::dot(e2, q) * inv;
      if (distance <= 0.0f || distance >= nearest) continue;
      nearest = distance;
      SurfaceHit hit;
      hit.triangle = t;
      hit.distance = distance;
      hit.barycentric = {1.0f - u - v, u, v};
      hit.point = ray.origin + distance * ray.direction;
      glm::vec3 n = glm::cross(e1, e2);
      const float length = glm::length(n);
      n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
      hit.normal = glm::dot(n, ray.direction) > 0.0f ? -n : n;
      int corner = 0;
      for (int c = 1; c < 3; ++c)
        if (glm::distance(positions[tri[c]], hit.point) < glm::distance(positions[tri[corner]], hit.point)) corner = c;
      hit.vertex = tri[corner];
      best = hit;
    }
  }
  return best;
}

}  // namespace avatara::geometry
