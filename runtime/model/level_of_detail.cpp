#include "runtime/model/level_of_detail.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <glm/geometric.hpp>

#include "runtime/body/rig.h"
#include "runtime/geometry/triangle_bvh.h"

namespace avatara::model {

namespace {

// Where each vertex of the new mesh lies on the old surface.
class SurfaceMap {
 public:
  SurfaceMap(const geometry::Mesh& from, const geometry::Mesh& to) : from_(from) {
    geometry::TriangleBvh bvh;
    bvh.build(from.positions, from.triangles);
    hits_.reserve(to.vertexCount());
    for (const glm::vec3& p : to.positions) {
      auto hit = bvh.nearest(p, from.positions);
      hits_.push_back(hit.value_or(geometry::SurfaceHit{}));  // an empty old mesh: corner 0 of triangle 0
    }
  }

  // A per-vertex value of the old mesh at the new vertex, blended barycentrically.
  template <typename ValueAt>
  auto blend(std::size_t to, ValueAt&& valueAt) const {
    const geometry::SurfaceHit& hit = hits_[to];
    const geometry::Triangle& t = from_.triangles[hit.triangle];
    return hit.barycentric.x * valueAt(t[0]) + hit.barycentric.y * valueAt(t[1]) + hit.barycentric.z * valueAt(t[2]);
  }

  body::VertexInfluences blendInfluences(std::size_t to, const body::SkinWeights& weights) const {
    const geometry::SurfaceHit& hit = hits_[to];
    const geometry::Triangle& t = from_.triangles[hit.triangle];
    std::map<std::uint16_t, float> byJoint;
    for (int c = 0; c < 3; ++c)
      for (const body::Influence& influence : weights.of(t[c])) byJoint[influence.joint] += hit.barycentric[c] * influence.weight;
    std::vector<body::Influence> sorted;
    for (const auto& [joint, weight] : byJoint) sorted.push_back({joint, weight});
    std::sort(sorted.begin(), sorted.end(), [](const body::Influence& a, const body::Influence& b) { return a.weight > b.weight; });
    body::VertexInfluences out{};
    for (std::size_t k = 0; k < out.size() && k < sorted.size(); ++k) out[k] = sorted[k];
    return out;  // fromInfluences normalises what the strongest four leave
  }

  // The old vertex nearest the new one's place on the old surface.
  std::uint32_t nearestCorner(std::size_t to) const { return hits_[to].vertex; }

  bool empty() const { return from_.triangles.empty(); }

 private:
  const geometry::Mesh& from_;
  std::vector<geometry::SurfaceHit> hits_;
};

body::SkinWeights carryWeights(const SurfaceMap& map, const body::SkinWeights& weights, std::size_t vertexCount) {
  std::vector<body::VertexInfluences> influences(vertexCount);
  for (std::size_t v = 0; v < vertexCount; ++v) influences[v] = map.blendInfluences(v, weights);
  return body::SkinWeights::fromInfluences(influences);
}

// A shape that names old vertices, made to name new ones: a vertex list keeps the vertices
// that lie at least half inside it, painted weights are interpolated.
RegionShape carryShape(const RegionShape& shape, const SurfaceMap& map, const geometry::Mesh& from,
                       const geometry::Mesh& to, const std::string& signature) {
  RegionShape carried = shape;
  carried.vertices.clear();
  carried.weights.clear();
  for (std::size_t v = 0; v < to.vertexCount(); ++v) {
    const float w = map.blend(v, [&](std::uint32_t old) {
      const glm::vec3 normal = old < from.normals.size() ? from.normals[old] : glm::vec3(0.0f);
      return shape.weight(from.positions[old], normal, old);
    });
    if (shape.kind == RegionShape::Kind::Vertices ? w < 0.5f : w <= 1e-4f) continue;
    carried.vertices.push_back(static_cast<std::uint32_t>(v));
    if (shape.kind == RegionShape::Kind::Painted) carried.weights.push_back(std::min(w, 1.0f));
  }
  if (shape.kind == RegionShape::Kind::Painted) carried.signature = signature;
  return carried;
}

void carryDefinition(RegionDefinition& definition, const SurfaceMap& map, const geometry::Mesh& from,
                     const geometry::Mesh& to) {
  if (!definition.perVertex()) return;
  const std::string signature = geometry::meshSignature(to);
  for (auto* groups : {&definition.include, &definition.exclude})
    for (RegionGroup& group : *groups)
      for (RegionShape& shape : group.shapes)
        if (shape.kind == RegionShape::Kind::Vertices || shape.kind == RegionShape::Kind::Painted)
          shape = carryShape(shape, map, from, to, signature);
}

std::uint32_t nearestVertex(const geometry::Mesh& mesh, const glm::vec3& p) {
  std::uint32_t best = 0;
  float bestDistance = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
    const float d = glm::distance(mesh.positions[i], p);
    if (d < bestDistance) bestDistance = d, best = static_cast<std::uint32_t>(i);
  }
  return best;
}

}  // namespace

std::vector<bool> pinnedVertices(const Avatar& avatar, const std::string& mesh) {
  const MeshInstance* instance = avatar.findMesh(mesh);
  std::vector<bool> pinned(instance ? instance->mesh.vertexCount() : 0, false);
  for (const Part& part : avatar.parts)
    for (const Landmark& landmark : part.geometry.landmarks)
      if (landmark.mesh == mesh && landmark.vertex && *landmark.vertex < pinned.size()) pinned[*landmark.vertex] = true;
  return pinned;
}

Status replaceMeshGeometry(Avatar& avatar, const std::string& id, geometry::Mesh coarser) {
  MeshInstance* instance = nullptr;
  for (Part& part : avatar.parts)
    for (MeshInstance& mesh : part.geometry.meshes)
      if (mesh.id == id) instance = &mesh;
  if (!instance) return Error{"the avatar has no mesh '" + id + "'"};
  if (auto problem = geometry::validate(coarser); !problem.empty()) return Error{"mesh '" + id + "': " + problem};
  for (const Part& part : avatar.parts)
    for (const DynamicMesh& dynamic : part.motion.dynamics)
      if (dynamic.mesh == id) return Error{"mesh '" + id + "' is moved by the mass-spring model; its vertices cannot be replaced"};
  if (coarser.normals.size() != coarser.vertexCount())
    geometry::computeVertexNormals(coarser.positions, coarser.triangles, coarser.normals);

  const geometry::Mesh old = std::move(instance->mesh);
  const SurfaceMap map(old, coarser);
  if (map.empty()) return Error{"mesh '" + id + "' has no triangles to carry its data from"};

  for (Part& part : avatar.parts) {
    for (Region& region : part.geometry.regions) {
      if (region.mesh != id) continue;
      carryDefinition(region.definition, map, old, coarser);
      Region selected = selectRegion(region.definition, coarser.positions, coarser.normals);
      region.vertices = std::move(selected.vertices);
      region.weights = std::move(selected.weights);
    }
    for (Landmark& landmark : part.geometry.landmarks)
      if (landmark.mesh == id && landmark.vertex) landmark.vertex = nearestVertex(coarser, landmark.position);

    if (!part.motion.rig) continue;
    const body::Rig& rig = *part.motion.rig;
    const bool skinned = rig.mesh == id;
    const bool shelled = std::any_of(rig.shells.begin(), rig.shells.end(), [&](const body::SkinnedShell& s) { return s.mesh == id; });
    if (!skinned && !shelled) continue;
    auto changed = std::make_shared<body::Rig>(rig);
    if (skinned) {
      changed->weights = carryWeights(map, rig.weights, coarser.vertexCount());
      // A shell's vertices remember the skin vertex they were made from: the nearest one now.
      for (body::SkinnedShell& shell : changed->shells)
        for (std::uint32_t& source : shell.source)
          if (source < old.vertexCount()) source = nearestVertex(coarser, old.positions[source]);
    }
    for (body::SkinnedShell& shell : changed->shells) {
      if (shell.mesh != id) continue;
      shell.weights = carryWeights(map, shell.weights, coarser.vertexCount());
      std::vector<std::uint32_t> source(coarser.vertexCount());
      for (std::size_t v = 0; v < source.size(); ++v) {
        const std::uint32_t was = map.nearestCorner(v);
        source[v] = was < shell.source.size() ? shell.source[was] : 0;
      }
      shell.source = std::move(source);
    }
    part.motion.rig = std::move(changed);
  }
  instance->mesh = std::move(coarser);
  return success();
}

Result<std::size_t> thinStrands(Avatar& avatar, const std::string& id, float share) {
  DynamicMesh* dynamic = nullptr;
  MeshInstance* instance = nullptr;
  for (Part& part : avatar.parts) {
    for (DynamicMesh& d : part.motion.dynamics)
      if (d.mesh == id) dynamic = &d;
    for (MeshInstance& m : part.geometry.meshes)
      if (m.id == id) instance = &m;
  }
  if (!dynamic || !instance) return Error{"the avatar has no mesh '" + id + "' that the mass-spring model moves"};
  if (!(share > 0.0f && share <= 1.0f)) return Error{"a share of strands must be in (0, 1]"};
  // Strands: the particles the springs join (union-find).
  const std::size_t n = dynamic->particles.size();
  std::vector<std::uint32_t> root(n);
  for (std::uint32_t i = 0; i < n; ++i) root[i] = i;
  const auto find = [&](std::uint32_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (const physics::Spring& s : dynamic->springs) root[find(s.i)] = find(s.j);
  std::vector<std::int64_t> strandOf(n, -1);
  std::vector<std::int64_t> strandOfRoot(n, -1);
  std::size_t strands = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    auto& s = strandOfRoot[find(i)];
    if (s < 0) s = std::int64_t(strands++);
    strandOf[i] = s;
  }
  if (strands < 8 || share == 1.0f) return strands;
  // Evenly: strand k is kept where the running share passes a whole number.
  const auto kept = [&](std::int64_t k) { return std::floor(float(k + 1) * share) > std::floor(float(k) * share); };
  std::vector<std::int64_t> particle(n, -1);
  DynamicMesh thinned;
  thinned.mesh = dynamic->mesh;
  thinned.parameters = dynamic->parameters;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!kept(strandOf[i])) continue;
    particle[i] = std::int64_t(thinned.particles.size());
    thinned.particles.push_back(dynamic->particles[i]);
    thinned.isStatic.push_back(dynamic->isStatic[i]);
    if (!dynamic->shapeOffsets.empty()) thinned.shapeOffsets.push_back(dynamic->shapeOffsets[i]);
  }
  for (physics::Spring s : dynamic->springs) {
    if (particle[s.i] < 0 || particle[s.j] < 0) continue;
    s.i = std::uint32_t(particle[s.i]), s.j = std::uint32_t(particle[s.j]);
    thinned.springs.push_back(s);
  }
  const geometry::Mesh& mesh = instance->mesh;
  const float widen = std::min(2.5f, 1.0f / std::sqrt(share));
  geometry::Mesh out;
  out.name = mesh.name;
  std::vector<std::int64_t> vertex(mesh.vertexCount(), -1);
  for (std::size_t v = 0; v < mesh.vertexCount() && v < dynamic->particleOf.size(); ++v) {
    const std::int64_t p = particle[dynamic->particleOf[v]];
    if (p < 0) continue;
    vertex[v] = std::int64_t(out.positions.size());
    const glm::vec3 centre = dynamic->particles[dynamic->particleOf[v]];
    out.positions.push_back(centre + (mesh.positions[v] - centre) * widen);
    thinned.particleOf.push_back(std::uint32_t(p));
  }
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const geometry::Triangle& tri = mesh.triangles[t];
    if (vertex[tri[0]] < 0 || vertex[tri[1]] < 0 || vertex[tri[2]] < 0) continue;
    out.triangles.push_back({std::uint32_t(vertex[tri[0]]), std::uint32_t(vertex[tri[1]]), std::uint32_t(vertex[tri[2]])});
    if (mesh.hasUvs())
      for (int c = 0; c < 3; ++c) out.cornerUvs.push_back(mesh.cornerUvs[3 * t + c]);
  }
  out.sourceFaceCount = out.triangles.size();
  geometry::computeVertexNormals(out.positions, out.triangles, out.normals);
  instance->mesh = std::move(out);
  *dynamic = std::move(thinned);
  std::size_t left = 0;
  for (std::int64_t k = 0; k < std::int64_t(strands); ++k) left += kept(k);
  return left;
}

SurfaceDeviation surfaceDeviation(const geometry::Mesh& full, std::span<const glm::vec3> fullMoved,
                                  const geometry::Mesh& level, std::span<const glm::vec3> levelMoved,
                                  std::span<const std::uint32_t> vertices) {
  SurfaceDeviation deviation;
  const SurfaceMap map(level, full);
  if (map.empty()) return deviation;
  for (std::size_t k = 0, n = vertices.empty() ? full.vertexCount() : vertices.size(); k < n; ++k) {
    const std::size_t v = vertices.empty() ? k : vertices[k];
    if (v >= full.vertexCount()) continue;
    const glm::vec3 at = map.blend(v, [&](std::uint32_t c) { return level.positions[c]; });
    const glm::vec3 moved = map.blend(v, [&](std::uint32_t c) { return levelMoved[c] - level.positions[c]; });
    deviation.rest = std::max(deviation.rest, glm::distance(at, full.positions[v]));
    deviation.motion = std::max(deviation.motion, glm::distance(moved, fullMoved[v] - full.positions[v]));
  }
  return deviation;
}

LevelMap mapLevel(const Avatar& full, const Avatar& level) {
  LevelMap map;
  for (std::size_t i = 0; const MeshInstance* coarse = level.meshAt(i); ++i) {
    auto& vertexOf = map.vertexOf.emplace_back();
    const MeshInstance* whole = full.meshAt(i);
    if (!whole || whole->mesh.positions == coarse->mesh.positions) continue;
    const SurfaceMap surface(whole->mesh, coarse->mesh);
    vertexOf.resize(coarse->mesh.vertexCount());
    for (std::size_t v = 0; v < vertexOf.size(); ++v) vertexOf[v] = surface.nearestCorner(v);
  }
  return map;
}

void gatherFrame(const LevelMap& map, const AvatarFrame& full, AvatarFrame& level) {
  for (std::size_t i = 0; i < level.meshes.size() && i < full.meshes.size() && i < map.vertexOf.size(); ++i) {
    const auto& vertexOf = map.vertexOf[i];
    MeshFrame& to = level.meshes[i];
    const MeshFrame& from = full.meshes[i];
    if (vertexOf.empty()) {
      to.positions = from.positions;
      to.normals = from.normals;
      continue;
    }
    for (std::size_t v = 0; v < vertexOf.size() && v < to.positions.size(); ++v) {
      to.positions[v] = from.positions[vertexOf[v]];
      to.normals[v] = from.normals[vertexOf[v]];
    }
  }
}

LevelSelector::LevelSelector(std::vector<float> thresholds, float hysteresis)
    : thresholds_(std::move(thresholds)), hysteresis_(hysteresis) {}

std::size_t LevelSelector::select(float projectedHeight) {
  // The level the height calls for with no memory.
  auto plain = [&](float height) {
    std::size_t level = 0;
    while (level < thresholds_.size() && height < thresholds_[level]) ++level;
    return level;
  };
  if (!started_) {
    started_ = true;
    return current_ = plain(projectedHeight);
  }
  // Coarser only once clearly below the current level's threshold, finer only once clearly
  // above the threshold of the level before.
  while (current_ < thresholds_.size() && projectedHeight < thresholds_[current_] * (1.0f - hysteresis_)) ++current_;
  while (current_ > 0 && projectedHeight > thresholds_[current_ - 1] * (1.0f + hysteresis_)) --current_;
  return current_;
}

}  // namespace avatara::model
