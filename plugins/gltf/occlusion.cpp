#include "plugins/gltf/occlusion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "runtime/body/rig.h"
#include "runtime/geometry/triangle_bvh.h"
#include "runtime/model/avatar.h"

namespace avatara::gltf {

namespace {

// Directions over the hemisphere about +z, cosine-weighted, evenly spread (a Fibonacci spiral
// on the disc, lifted): the same set for every vertex, so the bake has no noise.
std::vector<glm::vec3> hemisphere(int count) {
  std::vector<glm::vec3> directions;
  const float golden = std::numbers::pi_v<float> * (3.0f - std::sqrt(5.0f));
  for (int i = 0; i < count; ++i) {
    const float r = std::sqrt((float(i) + 0.5f) / float(count));
    const float a = golden * float(i);
    directions.emplace_back(r * std::cos(a), r * std::sin(a), std::sqrt(std::max(0.0f, 1.0f - r * r)));
  }
  return directions;
}

}  // namespace

float occlusionFactor(float exposure, float strength) {
  return glm::mix(1.0f, glm::mix(0.06f, 1.0f, glm::smoothstep(0.02f, 0.7f, exposure)), strength);
}

std::vector<std::vector<float>> bakeExposure(const model::Avatar& avatar, int directionCount) {
  // Where cavities matter: the head region's box, a little larger.
  geometry::Aabb focus;
  if (const model::Region* head = avatar.findRegion("head"))
    if (const model::MeshInstance* mesh = avatar.findMesh(head->mesh))
      for (std::uint32_t v : head->vertices) focus.extend(mesh->mesh.positions[v]);
  if (focus.empty()) focus = avatar.bounds();

  std::vector<std::string> transparent;
  if (const body::Rig* rig = avatar.rig())
    for (const body::RigidAttachment& a : rig->attachments)
      if (a.eyes) transparent.push_back(a.mesh);

  // Every occluding mesh's triangles, in one hierarchy.
  std::vector<glm::vec3> positions;
  std::vector<geometry::Triangle> triangles;
  std::vector<const model::MeshInstance*> meshes;
  for (const model::Part& part : avatar.parts)
    for (const model::MeshInstance& mesh : part.geometry.meshes) {
      meshes.push_back(&mesh);
      if (std::find(transparent.begin(), transparent.end(), mesh.id) != transparent.end()) continue;
      const auto base = std::uint32_t(positions.size());
      positions.insert(positions.end(), mesh.mesh.positions.begin(), mesh.mesh.positions.end());
      for (const geometry::Triangle& t : mesh.mesh.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
  geometry::TriangleBvh bvh;
  bvh.build(positions, triangles);
  const std::vector<glm::vec3> directions = hemisphere(directionCount);
  const float reach = 0.25f / std::max(avatar.metresPerUnit, 1e-6f);  // beyond a quarter metre nothing shades a cavity
  const float lift = 1e-4f / std::max(avatar.metresPerUnit, 1e-6f);

  std::vector<std::vector<float>> exposure;
  for (const model::MeshInstance* mesh : meshes) exposure.emplace_back(mesh->mesh.vertexCount(), 1.0f);
  const auto bake = [&](std::size_t m, std::uint32_t first, std::uint32_t step) {
    const geometry::Mesh& mesh = meshes[m]->mesh;
    for (std::uint32_t v = first; v < mesh.vertexCount(); v += step) {
      const glm::vec3 p = mesh.positions[v];
      if (glm::any(glm::lessThan(p, focus.min)) || glm::any(glm::greaterThan(p, focus.max))) continue;
      const glm::vec3 n = glm::length(mesh.normals[v]) > 0.0f ? glm::normalize(mesh.normals[v]) : glm::vec3(0, 0, 1);
      // A frame about the normal.
      const glm::vec3 helper = std::fabs(n.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
      const glm::vec3 t = glm::normalize(glm::cross(helper, n)), b = glm::cross(n, t);
      int open = 0;
      for (const glm::vec3& d : directions) {
        const glm::vec3 dir = d.x * t + d.y * b + d.z * n;
        if (!bvh.intersect({p + lift * n, dir}, positions, reach)) ++open;
      }
      exposure[m][v] = float(open) / float(directions.size());
    }
  };
  const unsigned threads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    std::vector<std::thread> workers;
    for (unsigned k = 0; k < threads; ++k) workers.emplace_back(bake, m, k, threads);
    for (std::thread& w : workers) w.join();
  }
  return exposure;
}

}  // namespace avatara::gltf
