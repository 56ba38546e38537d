#include "plugins/openmesh/mesh_topology.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/ModifiedButterFlyT.hh>

namespace avatara::plugins {

namespace {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// Faces OpenMesh refuses (non-manifold) are dropped and counted.
TriMesh toOpenMesh(const geometry::Mesh& mesh, std::size_t& rejected) {
  TriMesh out;
  std::vector<TriMesh::VertexHandle> handles;
  handles.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) handles.push_back(out.add_vertex(TriMesh::Point(p.x, p.y, p.z)));
  rejected = 0;
  for (const auto& t : mesh.triangles)
    if (!out.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid()) ++rejected;
  return out;
}

geometry::Mesh fromOpenMesh(TriMesh& mesh, const std::string& name) {
  mesh.garbage_collection();
  geometry::Mesh out;
  out.name = name;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  for (auto f : mesh.faces()) {
    geometry::Triangle t{};
    int i = 0;
    for (auto v : mesh.fv_range(f)) t[i++] = static_cast<std::uint32_t>(v.idx());
    out.triangles.push_back(t);
  }
  out.sourceFaceCount = out.triangles.size();
  geometry::computeVertexNormals(out.positions, out.triangles, out.normals);
  return out;
}

}  // namespace

Result<geometry::Mesh> subdivide(const geometry::Mesh& mesh, int steps) {
  if (steps < 1 || steps > 4) return Error{"subdivision steps must be 1..4"};
  std::size_t rejected = 0;
  TriMesh om = toOpenMesh(mesh, rejected);
  OpenMesh::Subdivider::Uniform::ModifiedButterflyT<TriMesh> butterfly;
  butterfly.attach(om);
  const bool ok = butterfly(static_cast<std::size_t>(steps));
  butterfly.detach();
  if (!ok) return Error{"OpenMesh could not subdivide mesh '" + mesh.name + "'"};
  return fromOpenMesh(om, mesh.name);
}

Result<geometry::Mesh> decimate(const geometry::Mesh& mesh, float keep) {
  if (!(keep > 0.0f && keep <= 1.0f)) return Error{"the share of vertices to keep must be in (0, 1]"};
  std::size_t rejected = 0;
  TriMesh om = toOpenMesh(mesh, rejected);
  OpenMesh::Decimater::DecimaterT<TriMesh> decimater(om);
  OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();
  if (!decimater.initialize()) return Error{"OpenMesh could not set up decimation of mesh '" + mesh.name + "'"};
  decimater.decimate_to(static_cast<std::size_t>(keep * float(om.n_vertices())));
  return fromOpenMesh(om, mesh.name);
}

}  // namespace avatara::plugins
