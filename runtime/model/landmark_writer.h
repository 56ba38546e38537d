// Writes moved landmarks back into an avatar description: each <landmark name="..."> keeps its
// place, its other attributes and the text around it; only its point changes (`near` for a
// landmark snapped to a mesh, `position` for a free one). Atomic.
#pragma once

#include <filesystem>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/model/avatar.h"

namespace avatara::model {

Status writeLandmarks(const std::filesystem::path& description, const std::vector<Landmark>& landmarks);

// The same with each point given as the attribute's text ("0 1.517 0.160"): to put back what
// a file said before, as it said it.
struct LandmarkPoint {
  std::string name;
  std::string text;
};
Status writeLandmarkPoints(const std::filesystem::path& description, const std::vector<LandmarkPoint>& points);

// The point attribute (`near` or `position`) of every landmark of a description, as written.
std::vector<LandmarkPoint> readLandmarkPoints(const std::filesystem::path& description);

}  // namespace avatara::model
