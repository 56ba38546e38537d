// Changing a mesh's topology while keeping its shape, through OpenMesh: a finer mesh by
// interpolating subdivision (modified butterfly: old vertices stay where they are), a coarser
// one by quadric-error decimation (kept vertices stay where they are). Layouts and regions
// defined in space must behave the same on either, which is how the tests prove they do not
// depend on vertex ids.
#pragma once

#include "runtime/core/result.h"
#include "runtime/geometry/mesh.h"

namespace avatara::plugins {

// One or more subdivision steps; each roughly quadruples the triangles.
Result<geometry::Mesh> subdivide(const geometry::Mesh& mesh, int steps = 1);

// Collapses edges until about `keep` (0..1) of the vertices remain.
Result<geometry::Mesh> decimate(const geometry::Mesh& mesh, float keep);

}  // namespace avatara::plugins
