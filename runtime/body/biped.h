// The biped template (samples/skeletons/biped.xml) and fitting it to an avatar: each template
// joint is placed from the avatar's markers, giving a skeleton in the avatar's rest pose with
// joint frames aligned to the world (rest rotations identity).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runtime/body/marker_fit.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"

namespace avatara::body {

struct BipedJoint {
  std::string name;
  std::string parent;
  std::string at;                  // a marker, or empty when placed between two
  std::string from, to;            // between="from to"
  float t = 0.0f;
  float lateral = 0.0f;            // across the palm, share of the hand's length (+ toward the thumb)
  bool end = false;                // a bone's tip: positioned, never animated or weighted
  int line = 0;
};

struct BipedTemplate {
  std::filesystem::path file;
  std::vector<BipedJoint> joints;  // parents first
};

Result<BipedTemplate> loadBipedTemplate(const std::filesystem::path& file);

// The template's joints at the avatar's markers; a marker named after a joint places that
// joint there instead (the finger joints addFingerMarkers fits to the mesh). A marker the
// template needs and the avatar lacks is an error naming the template's line.
Result<Skeleton> fitSkeleton(const BipedTemplate& biped, const Markers& markers);

}  // namespace avatara::body
