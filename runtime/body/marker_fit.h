// Markers an animator would place to fit a skeleton — chin, neck, shoulders, elbows, wrists,
// hips, knees, ankles, toes — estimated from the geometry of a standing human mesh (Y up,
// facing +z, arms out in an A- or T-pose). Each estimate starts from body proportions and is
// pulled to the centre of the limb around it. The editor lets an animator move them later.
#pragma once

#include <map>
#include <string>

#include <glm/vec3.hpp>

#include "runtime/core/result.h"
#include "runtime/geometry/mesh.h"

namespace avatara::body {

using Markers = std::map<std::string, glm::vec3>;

// Fails when the mesh does not look like a standing figure (e.g. no gap between the legs).
Result<Markers> fitMarkers(const geometry::Mesh& body);

}  // namespace avatara::body
