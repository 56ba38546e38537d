#include "runtime/geometry/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace avatara::geometry {

namespace {

constexpr std::uint32_t kLeafSize = 4;

bool hitsBox(const Aabb& box, const glm::vec3& origin, const glm::vec3& inverse, float farthest) {
  float enter = 0.0f, leave = farthest;
  for (int axis = 0; axis < 3; ++axis) {
    // A ray parallel to the axis (inverse ±inf) is inside the slab or never: (min − origin) × inf
    // would be NaN for an origin on the slab's face, and NaN fails every test.
    if (std::isinf(inverse[axis])) {
      if (origin[axis] < box.min[axis] || origin[axis] > box.max[axis]) return false;
      continue;
    }
    const float t0 = (box.min[axis] - origin[axis]) * inverse[axis], t1 = (box.max[axis] - origin[axis]) * inverse[axis];
    enter = std::max(enter, std::min(t0, t1));
    leave = std::min(leave, std::max(t0, t1));
  }
  return enter <= leave;
}

float distanceToBox(const Aabb& box, const glm::vec3& p) {
  const glm::vec3 outside = glm::max(glm::max(box.min - p, p - box.max), glm::vec3(0.0f));
  return glm::length(outside);
}

// The barycentric coordinates of the point of triangle abc nearest p, by the Voronoi regions
// of its corners, edges and face (Ericson, Real-Time Collision Detection, 5.1.5).
glm::vec3 nearestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return {1.0f, 0.0f, 0.0f};
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) return {0.0f, 1.0f, 0.0f};
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
    const float v = d1 / (d1 - d3);
    return {1.0f - v, v, 0.0f};
  }
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) return {0.0f, 0.0f, 1.0f};
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
    const float w = d2 / (d2 - d6);
    return {1.0f - w, 0.0f, w};
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0f, 1.0f - w, w};
  }
  const float sum = va + vb + vc;
  if (!(sum > 0.0f)) return {1.0f, 0.0f, 0.0f};  // a degenerate triangle: its first corner
  const float v = vb / sum, w = vc / sum;
  return {1.0f - v - w, v, w};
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

std::optional<SurfaceHit> TriangleBvh::nearest(const glm::vec3& point, std::span<const glm::vec3> positions,
                                                float maxDistance) const {
  if (nodes_.empty()) return std::nullopt;
  std::optional<SurfaceHit> best;
  float bound = maxDistance;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t i = stack[--top];
    const Node& node = nodes_[i];
    if (distanceToBox(node.box, point) > bound) continue;
    if (node.count == 0) {
      // The nearer child last, so that it is searched first and tightens the bound.
      const std::uint32_t a = i + 1, b = node.first;
      const bool aNearer = distanceToBox(nodes_[a].box, point) <= distanceToBox(nodes_[b].box, point);
      stack[top++] = aNearer ? b : a;
      stack[top++] = aNearer ? a : b;
      continue;
    }
    for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
      const std::uint32_t t = order_[k];
      const Triangle& tri = triangles_[t];
      const glm::vec3 &a = positions[tri[0]], &b = positions[tri[1]], &c = positions[tri[2]];
      const glm::vec3 w = nearestOnTriangle(point, a, b, c);
      const glm::vec3 q = w.x * a + w.y * b + w.z * c;
      const float distance = glm::distance(point, q);
      if (distance > bound || (best && distance >= best->distance)) continue;
      bound = distance;
      SurfaceHit hit;
      hit.triangle = t;
      hit.distance = distance;
      hit.point = q;
      hit.barycentric = w;
      glm::vec3 n = glm::cross(b - a, c - a);
      const float length = glm::length(n);
      hit.normal = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
      hit.vertex = tri[w.x >= w.y && w.x >= w.z ? 0 : (w.y >= w.z ? 1 : 2)];
      best = hit;
    }
  }
  return best;
}

}  // namespace avatara::geometry
