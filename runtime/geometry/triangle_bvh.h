// Picking on a deforming mesh: a bounding-volume hierarchy over its triangles, built once for
// the topology and refitted (boxes recomputed bottom-up, the tree kept) whenever the vertices
// move, so that a ray finds the surface under the cursor in microseconds while a muscle
// deforms the face, instead of testing every triangle on every mouse move.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/geometry/aabb.h"
#include "runtime/geometry/mesh.h"

namespace avatara::geometry {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // need not be unit length; distances are in its units
};

struct SurfaceHit {
  std::uint32_t triangle = 0;
  float distance = 0.0f;        // along the ray, in units of its direction
  glm::vec3 point{0.0f};
  glm::vec3 barycentric{0.0f};  // of the triangle's corners
  glm::vec3 normal{0.0f};       // the triangle's unit normal, turned toward the ray's origin
  std::uint32_t vertex = 0;     // the triangle's corner nearest the point
};

class TriangleBvh {
 public:
  void build(std::span<const glm::vec3> positions, std::span<const Triangle> triangles);
  // The same triangles at new positions (same count): boxes recomputed, tree kept.
  void refit(std::span<const glm::vec3> positions);
  // The nearest hit in front of the ray's origin and nearer than `maxDistance` (in the ray's
  // units), if any; positions as last built or refitted. A bounded ray (occlusion within a
  // reach) skips every box beyond it.
  std::optional<SurfaceHit> intersect(const Ray& ray, std::span<const glm::vec3> positions,
                                      float maxDistance = std::numeric_limits<float>::max()) const;

  // The point of the surface nearest `point` and within `maxDistance` of it (distance is then
  // Euclidean), if any: how data on one mesh's vertices is carried to another over the same
  // surface (a coarser level of detail).
  std::optional<SurfaceHit> nearest(const glm::vec3& point, std::span<const glm::vec3> positions,
                                    float maxDistance = std::numeric_limits<float>::max()) const;

  bool empty() const { return nodes_.empty(); }
  std::size_t nodeCount() const { return nodes_.size(); }

 private:
  struct Node {
    Aabb box;
    std::uint32_t first = 0;   // leaf: first entry of order_; inner: index of the second child
    std::uint32_t count = 0;   // leaf: triangles; 0 for an inner node, whose first child follows it
  };
  std::uint32_t buildNode(std::span<const glm::vec3> centroids, std::uint32_t begin, std::uint32_t end);
  Aabb triangleBox(std::uint32_t triangle, std::span<const glm::vec3> positions) const;

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;  // triangle ids, grouped by leaf
  std::vector<Triangle> triangles_;
};

}  // namespace avatara::geometry
