#include "plugins/openmesh/levels_of_detail.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <glm/geometric.hpp>

#include "runtime/body/rig.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/model/level_of_detail.h"

namespace avatara::plugins {

namespace {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// A collapse where the motion strains the surface costs this much more per unit of strain.
constexpr float kStrainImportance = 40.0f;

// The distinct texture coordinates each vertex has on its corners: one inside a chart, more
// on a seam.
std::vector<std::vector<glm::vec2>> uvsPerVertex(const geometry::Mesh& mesh) {
  std::vector<std::vector<glm::vec2>> uvs(mesh.vertexCount());
  if (!mesh.hasUvs()) return uvs;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    for (int c = 0; c < 3; ++c) {
      auto& list = uvs[mesh.triangles[t][c]];
      const glm::vec2 uv = mesh.cornerUvs[3 * t + c];
      if (std::none_of(list.begin(), list.end(), [&](const glm::vec2& u) { return glm::distance(u, uv) < 1e-5f; }))
        list.push_back(uv);
    }
  return uvs;
}

// The key of a triangle whatever corner it starts at: its corners rotated to put the smallest first.
std::array<std::uint32_t, 3> canonical(const geometry::Triangle& t, int& rotation) {
  rotation = t[0] <= t[1] && t[0] <= t[2] ? 0 : (t[1] <= t[2] ? 1 : 2);
  return {t[rotation], t[(rotation + 1) % 3], t[(rotation + 2) % 3]};
}

// Corner texture coordinates for the simplified triangles (in original vertex ids): a triangle
// that survived unchanged keeps its own; a new one takes each corner's single coordinate, and
// at a seam vertex the one of its coordinates nearest the rest of the triangle's.
std::vector<glm::vec2> carryUvs(const geometry::Mesh& mesh, const std::vector<geometry::Triangle>& triangles,
                                const std::vector<std::vector<glm::vec2>>& uvs) {
  std::map<std::array<std::uint32_t, 3>, std::size_t> original;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    int rotation = 0;
    original.emplace(canonical(mesh.triangles[t], rotation), t);
  }
  std::vector<glm::vec2> corners;
  corners.reserve(3 * triangles.size());
  for (const geometry::Triangle& t : triangles) {
    int rotation = 0;
    if (auto it = original.find(canonical(t, rotation)); it != original.end()) {
      const std::size_t o = it->second;
      int from = 0;
      canonical(mesh.triangles[o], from);
      // Corner c of t is corner (c - rotation + from) of the original.
      for (int c = 0; c < 3; ++c) corners.push_back(mesh.cornerUvs[3 * o + (c - rotation + from + 3) % 3]);
      continue;
    }
    glm::vec2 anchor(0.0f);
    int anchors = 0;
    for (std::uint32_t v : t)
      if (uvs[v].size() == 1) anchor += uvs[v][0], ++anchors;
    std::array<glm::vec2, 3> chosen{};
    if (anchors > 0) {
      anchor /= float(anchors);
      for (int c = 0; c < 3; ++c) {
        const auto& list = uvs[t[c]];
        chosen[c] = list.empty() ? anchor : *std::min_element(list.begin(), list.end(), [&](const glm::vec2& a, const glm::vec2& b) {
          return glm::distance(a, anchor) < glm::distance(b, anchor);
        });
      }
    } else {
      // Every corner on a seam: the combination spanning the least of the texture.
      float best = std::numeric_limits<float>::max();
      const auto &l0 = uvs[t[0]], &l1 = uvs[t[1]], &l2 = uvs[t[2]];
      for (const auto& a : l0)
        for (const auto& b : l1)
          for (const auto& c : l2) {
            const float span = glm::distance(a, b) + glm::distance(b, c) + glm::distance(c, a);
            if (span < best) best = span, chosen = {a, b, c};
          }
    }
    corners.insert(corners.end(), chosen.begin(), chosen.end());
  }
  return corners;
}

// The quadric error of a collapse, scaled by how much the removed vertex matters to the face's
// motion, so that the simplification spends its triangles where the face bends most; and a
// collapse refused when a triangle it leaves would face against the original surface at its
// corners (OpenMesh's own check compares with the last step only, so a thin fold such as an
// ear's rim can turn over a little at a time).
template <typename Mesh>
class ModGuidedQuadric : public OpenMesh::Decimater::ModQuadricT<Mesh> {
 public:
  using Base = OpenMesh::Decimater::ModQuadricT<Mesh>;
  using Handle = OpenMesh::Decimater::ModHandleT<ModGuidedQuadric<Mesh>>;
  using CollapseInfo = typename Base::CollapseInfo;
  explicit ModGuidedQuadric(Mesh& mesh) : Base(mesh), mesh_(mesh) {}
  std::vector<float> importance;         // per OpenMesh vertex; empty: all 1
  std::vector<glm::vec3> restNormals;    // per OpenMesh vertex, the original surface's

  float collapse_priority(const CollapseInfo& info) override {
    const float error = Base::collapse_priority(info);
    if (error < 0.0f) return error;
    if (!restNormals.empty() && turnsOver(info)) return float(Base::ILLEGAL_COLLAPSE);
    return importance.empty() ? error : error * importance[std::size_t(info.v0.idx())];
  }

 private:
  bool turnsOver(const CollapseInfo& info) const {
    for (auto face : mesh_.vf_range(info.v0)) {
      if (face == info.fl || face == info.fr) continue;
      glm::vec3 p[3], expected(0.0f);
      int i = 0;
      for (auto v : mesh_.fv_range(face)) {
        const auto moved = v == info.v0 ? info.v1 : v;
        const auto& q = mesh_.point(moved);
        p[i++] = {q[0], q[1], q[2]};
        expected += restNormals[std::size_t(moved.idx())];
      }
      if (glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), expected) <= 0.0f) return true;
    }
    return false;
  }
  Mesh& mesh_;
};

// How much the face's motion strains the surface at each vertex: over probe poses (every viseme,
// the jaw wide open, a blink, a smile, a pucker), the largest difference between a vertex's
// displacement and a neighbour's, relative to their distance. It is largest where the motion
// tears neighbours apart — the lips where they part (strain 10 and more), the lids' edges.
struct FaceStrain {
  std::string mesh;  // the mesh the face moves; empty without a face
  std::vector<float> strain;
};

FaceStrain faceStrain(const model::Avatar& avatar) {
  auto face = face::loadFaceModel(avatar);
  if (!face) return {};
  const std::size_t index = face->rig.faceMesh();
  const geometry::Mesh& rest = avatar.meshAt(index)->mesh;
  std::vector<face::ActionUnitWeights> probes = {{{26, 1.0f}, {27, 1.0f}}, {{45, 1.0f}}, {{6, 1.0f}, {12, 1.0f}}, {{18, 1.0f}, {22, 1.0f}}};
  std::vector<std::size_t> visemes;
  for (int id = 1; id <= 20; ++id)
    if (auto v = face->bound.viseme(id)) visemes.push_back(*v);
  std::vector<float> strain(rest.vertexCount(), 0.0f);
  auto measure = [&](const face::FaceBlend& blend) {
    model::AvatarFrame frame = model::restFrame(avatar);
    face::evaluate(avatar, face->rig, blend.pose(), frame);
    const auto& moved = frame.meshes[index].positions;
    for (const geometry::Triangle& t : rest.triangles)
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t a = t[c], b = t[(c + 1) % 3];
        const float apart = glm::distance(rest.positions[a], rest.positions[b]);
        if (apart <= 0.0f) continue;
        const float s = glm::distance(moved[a] - rest.positions[a], moved[b] - rest.positions[b]) / apart;
        strain[a] = std::max(strain[a], s);
        strain[b] = std::max(strain[b], s);
      }
  };
  for (const auto& units : probes) {
    face::FaceBlend blend(face->rig, face->bound);
    blend.addActionUnits(units);
    measure(blend);
  }
  for (std::size_t v : visemes) {
    face::FaceBlend blend(face->rig, face->bound);
    blend.addViseme(v);
    measure(blend);
  }
  return {avatar.meshAt(index)->id, std::move(strain)};
}

// A shell's inner vertices (not on its hem), with how far each stands off the skin vertex it
// was made from.
struct ShellCover {
  const body::SkinnedShell* shell = nullptr;
  const geometry::Mesh* mesh = nullptr;
  std::vector<bool> hem;
  std::vector<float> offset;
};

std::vector<ShellCover> shellCovers(const model::Avatar& avatar, const body::Rig& rig, const geometry::Mesh& skin) {
  std::vector<ShellCover> covers;
  for (const body::SkinnedShell& shell : rig.shells) {
    // A scarf swings away from what it lies on: it hides nothing for good.
    const bool moves = std::any_of(avatar.parts.begin(), avatar.parts.end(), [&](const model::Part& part) {
      return std::any_of(part.motion.dynamics.begin(), part.motion.dynamics.end(),
                         [&](const model::DynamicMesh& d) { return d.mesh == shell.mesh; });
    });
    if (moves) continue;
    const model::MeshInstance* garment = avatar.findMesh(shell.mesh);
    if (!garment || shell.source.size() != garment->mesh.vertexCount()) continue;
    ShellCover cover{&shell, &garment->mesh, std::vector<bool>(shell.source.size(), false), std::vector<float>(shell.source.size(), 0.0f)};
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (const auto& t : garment->mesh.triangles)
      for (int c = 0; c < 3; ++c) ++uses[std::minmax(t[c], t[(c + 1) % 3])];
    for (const auto& [edge, count] : uses)
      if (count == 1) cover.hem[edge.first] = cover.hem[edge.second] = true;
    for (std::size_t v = 0; v < shell.source.size(); ++v)
      if (shell.source[v] < skin.vertexCount())
        cover.offset[v] = glm::distance(garment->mesh.positions[v], skin.positions[shell.source[v]]);
    covers.push_back(std::move(cover));
  }
  return covers;
}

// Per mesh, the vertices a garment covers whole. On the skin: those a shell was made from at
// its inner vertices. On a garment: those another garment, standing farther off the skin, covers
// the same way (a shirt's tail over the trousers' waist). Meshes with none are left out.
std::map<std::string, std::vector<bool>> coveredVertices(const model::Avatar& avatar) {
  const body::Rig* rig = avatar.rig();
  const model::MeshInstance* skin = rig ? avatar.findMesh(rig->mesh) : nullptr;
  if (!skin) return {};
  const auto covers = shellCovers(avatar, *rig, skin->mesh);
  // Per skin vertex, the farthest offset of a shell covering it.
  std::vector<float> outermost(skin->mesh.vertexCount(), -1.0f);
  for (const ShellCover& cover : covers)
    for (std::size_t v = 0; v < cover.hem.size(); ++v)
      if (!cover.hem[v] && cover.shell->source[v] < outermost.size())
        outermost[cover.shell->source[v]] = std::max(outermost[cover.shell->source[v]], cover.offset[v]);
  std::map<std::string, std::vector<bool>> covered;
  auto& onSkin = covered[rig->mesh];
  onSkin.resize(skin->mesh.vertexCount());
  for (std::size_t v = 0; v < onSkin.size(); ++v) onSkin[v] = outermost[v] >= 0.0f;
  // Another garment must stand clearly farther out to hide this one.
  constexpr float kClearance = 0.001f;
  for (const ShellCover& cover : covers) {
    auto& onShell = covered[cover.shell->mesh];
    onShell.resize(cover.offset.size());
    for (std::size_t v = 0; v < onShell.size(); ++v) {
      const std::uint32_t s = cover.shell->source[v];
      onShell[v] = s < outermost.size() && outermost[s] > cover.offset[v] + kClearance;
    }
  }
  std::erase_if(covered, [](const auto& entry) { return std::find(entry.second.begin(), entry.second.end(), true) == entry.second.end(); });
  return covered;
}

// The mesh without the triangles under its garments (every corner covered): nobody sees them,
// so a level spends its triangles where they show, and a coarser skin cannot poke through a
// coarser shirt. `kept` is each remaining vertex's index in `mesh`.
geometry::Mesh withoutCovered(const geometry::Mesh& mesh, const std::vector<bool>& covered, std::vector<std::uint32_t>& kept) {
  geometry::Mesh out;
  out.name = mesh.name;
  std::vector<std::uint32_t> index(mesh.vertexCount(), std::numeric_limits<std::uint32_t>::max());
  kept.clear();
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    geometry::Triangle tri = mesh.triangles[t];
    if (covered[tri[0]] && covered[tri[1]] && covered[tri[2]]) continue;
    for (auto& v : tri) {
      if (index[v] == std::numeric_limits<std::uint32_t>::max()) {
        index[v] = static_cast<std::uint32_t>(kept.size());
        kept.push_back(v);
        out.positions.push_back(mesh.positions[v]);
        out.normals.push_back(v < mesh.normals.size() ? mesh.normals[v] : glm::vec3(0.0f, 0.0f, 1.0f));
      }
      v = index[v];
    }
    out.triangles.push_back(tri);
    if (mesh.hasUvs())
      for (int c = 0; c < 3; ++c) out.cornerUvs.push_back(mesh.cornerUvs[3 * t + c]);
  }
  out.sourceFaceCount = out.triangles.size();
  return out;
}

template <typename T>
std::vector<T> pick(const std::vector<T>& values, const std::vector<std::uint32_t>& kept) {
  if (values.empty()) return {};
  std::vector<T> out(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) out[i] = values[kept[i]];
  return out;
}

}  // namespace

Result<geometry::Mesh> simplify(const geometry::Mesh& mesh, std::size_t triangles, const SimplificationGuide& guide) {
  if (mesh.triangles.empty()) return Error{"mesh '" + mesh.name + "' has no triangles to simplify"};
  TriMesh om;
  om.request_vertex_status();
  om.request_edge_status();
  om.request_face_status();
  om.request_face_normals();
  // OpenMesh's handles are numbered as added; `original` maps each back to the mesh's vertex.
  std::vector<std::uint32_t> original(mesh.vertexCount());
  for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    const auto& p = mesh.positions[v];
    om.add_vertex(TriMesh::Point(p.x, p.y, p.z));
    original[v] = v;
  }
  // A triangle OpenMesh cannot link in (a non-manifold fan, as where a set of teeth shares a
  // corner) gets copies of its corners, locked, so that the level keeps it as it is; the
  // output merges the copies back into their vertices. OpenMesh's complaints about them are
  // expected, not news.
  ::omerr().disable();
  std::vector<TriMesh::VertexHandle> copies;
  for (const auto& t : mesh.triangles) {
    if (om.add_face(om.vertex_handle(int(t[0])), om.vertex_handle(int(t[1])), om.vertex_handle(int(t[2]))).is_valid())
      continue;
    std::array<TriMesh::VertexHandle, 3> corners;
    for (int c = 0; c < 3; ++c) {
      const auto& p = mesh.positions[t[c]];
      corners[c] = om.add_vertex(TriMesh::Point(p.x, p.y, p.z));
      original.push_back(t[c]);
      copies.push_back(corners[c]);
    }
    om.add_face(corners[0], corners[1], corners[2]);
  }
  ::omerr().enable();
  om.update_face_normals();

  const auto uvs = uvsPerVertex(mesh);
  for (auto handle : om.vertices()) {
    const std::uint32_t v = original[std::size_t(handle.idx())];
    const bool edge = om.is_boundary(handle) && !(v < guide.opened.size() && guide.opened[v]);
    const bool keep = edge || uvs[v].size() > 1 || (v < guide.pinned.size() && guide.pinned[v]);
    if (keep) om.status(handle).set_locked(true);
  }
  // A copied corner's original is kept too, so that the copy and its vertex stay one.
  for (auto handle : copies) om.status(om.vertex_handle(int(original[std::size_t(handle.idx())]))).set_locked(true);

  OpenMesh::Decimater::DecimaterT<TriMesh> decimater(om);
  ModGuidedQuadric<TriMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle flipping;
  OpenMesh::Decimater::ModAspectRatioT<TriMesh>::Handle aspect;
  decimater.add(quadric);
  decimater.add(flipping);
  decimater.add(aspect);
  // No collapse may leave a sliver longer than ten times its height where there was none.
  decimater.module(aspect).set_aspect_ratio(10.0f);
  decimater.module(quadric).unset_max_err();
  {
    auto& normals = decimater.module(quadric).restNormals;
    normals.resize(om.n_vertices());
    std::vector<glm::vec3> rest;
    geometry::computeVertexNormals(mesh.positions, mesh.triangles, rest);
    for (auto handle : om.vertices()) normals[std::size_t(handle.idx())] = rest[original[std::size_t(handle.idx())]];
  }
  if (!guide.strain.empty()) {
    auto& importance = decimater.module(quadric).importance;
    importance.resize(om.n_vertices());
    for (auto handle : om.vertices()) {
      const std::uint32_t v = original[std::size_t(handle.idx())];
      importance[std::size_t(handle.idx())] = 1.0f + kStrainImportance * (v < guide.strain.size() ? guide.strain[v] : 0.0f);
    }
  }
  decimater.module(flipping).set_max_normal_deviation(45.0);
  if (!decimater.initialize()) return Error{"OpenMesh could not set up decimation of mesh '" + mesh.name + "'"};
  decimater.decimate_to_faces(0, triangles);

  // Read the result in original vertex ids, then number the survivors.
  std::vector<geometry::Triangle> kept;
  for (auto f : om.faces()) {
    if (om.status(f).deleted()) continue;
    geometry::Triangle t{};
    int i = 0;
    for (auto v : om.fv_range(f)) t[i++] = original[std::size_t(v.idx())];
    kept.push_back(t);
  }
  geometry::Mesh out;
  out.name = mesh.name;
  if (mesh.hasUvs()) out.cornerUvs = carryUvs(mesh, kept, uvs);
  std::vector<std::uint32_t> renumber(mesh.vertexCount(), std::numeric_limits<std::uint32_t>::max());
  for (auto& t : kept)
    for (auto& v : t) {
      if (renumber[v] == std::numeric_limits<std::uint32_t>::max()) {
        renumber[v] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
      }
      v = renumber[v];
    }
  out.triangles = std::move(kept);
  out.sourceFaceCount = out.triangles.size();
  geometry::computeVertexNormals(out.positions, out.triangles, out.normals);
  return out;
}

namespace {

// A mesh a level simplifies, as it shows (the triangles its garments hide dropped), with its
// guide: what every level's share starts from.
struct Simplifiable {
  std::string id;
  std::size_t triangles = 0;  // the mesh's own, which the share counts against
  geometry::Mesh shown;
  SimplificationGuide guide;
};

std::vector<Simplifiable> simplifiable(const model::Avatar& avatar) {
  const FaceStrain face = faceStrain(avatar);
  const auto covered = coveredVertices(avatar);
  std::vector<std::string> moved;
  for (const model::Part& part : avatar.parts)
    for (const model::DynamicMesh& dynamic : part.motion.dynamics) moved.push_back(dynamic.mesh);
  std::vector<Simplifiable> meshes;
  for (const model::Part& part : avatar.parts)
    for (const model::MeshInstance& instance : part.geometry.meshes) {
      if (instance.mesh.triangleCount() < kLeastSimplified) continue;
      if (std::find(moved.begin(), moved.end(), instance.id) != moved.end()) continue;
      Simplifiable mesh{instance.id, instance.mesh.triangleCount(), instance.mesh,
                        {model::pinnedVertices(avatar, instance.id), instance.id == face.mesh ? face.strain : std::vector<float>{}, {}}};
      if (auto it = covered.find(instance.id); it != covered.end()) {
        std::vector<std::uint32_t> kept;
        mesh.shown = withoutCovered(instance.mesh, it->second, kept);
        mesh.guide = {pick(mesh.guide.pinned, kept), pick(mesh.guide.strain, kept), {}};
        // The edge left where the hidden triangles were is under the clothes: free to simplify.
        mesh.guide.opened.assign(mesh.shown.vertexCount(), false);
        for (std::size_t v = 0; v < kept.size(); ++v) mesh.guide.opened[v] = it->second[kept[v]];
      }
      meshes.push_back(std::move(mesh));
    }
  return meshes;
}

Result<model::Avatar> levelOf(const model::Avatar& avatar, const std::vector<Simplifiable>& meshes, float share) {
  model::Avatar level = avatar;
  if (share == 1.0f) return level;
  for (const Simplifiable& mesh : meshes) {
    const auto target = static_cast<std::size_t>(std::lround(share * float(mesh.triangles)));
    AVATARA_TRY(coarser, simplify(mesh.shown, std::min(target, mesh.shown.triangleCount()), mesh.guide));
    AVATARA_CHECK(model::replaceMeshGeometry(level, mesh.id, std::move(coarser)));
  }
  // Hair keeps the share of its strands, wider (a scarf, in one piece, is kept whole).
  for (const model::Part& part : avatar.parts)
    for (const model::DynamicMesh& dynamic : part.motion.dynamics)
      if (const model::MeshInstance* m = avatar.findMesh(dynamic.mesh); m && m->mesh.triangleCount() >= kLeastSimplified)
        AVATARA_CHECK(model::thinStrands(level, dynamic.mesh, share));
  return level;
}

}  // namespace

Result<model::Avatar> makeLevel(const model::Avatar& avatar, float share) {
  if (!(share > 0.0f && share <= 1.0f)) return Error{"a level keeps a share of the triangles in (0, 1]"};
  if (share == 1.0f) return avatar;
  return levelOf(avatar, simplifiable(avatar), share);
}

// The face's strain and what the clothes hide are worked out once for all the levels.
Result<std::vector<model::Avatar>> makeLevels(const model::Avatar& avatar) {
  const std::vector<Simplifiable> meshes = simplifiable(avatar);
  std::vector<model::Avatar> levels;
  for (float share : model::kLevelShares) {
    AVATARA_TRY(level, levelOf(avatar, meshes, share));
    levels.push_back(std::move(level));
  }
  return levels;
}

}  // namespace avatara::plugins
