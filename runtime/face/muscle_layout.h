// A muscle layout: what an animator authors for a face (docs/muscle-layout.md). Muscles are
// placed in the mesh's space, not on vertex ids, so one layout fits any mesh of similar
// proportions. Regions restrict what a muscle or rotator may move (the upper lip, the jaw).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/face/linear_muscle.h"
#include "runtime/face/rotator.h"
#include "runtime/face/sphincter_muscle.h"
#include "runtime/model/region.h"

namespace avatara::face {

enum class Side { Centre, Left, Right };
const char* toString(Side side);

struct NamedRegion {
  std::string name;
  model::RegionDefinition definition;
  bool operator==(const NamedRegion&) const = default;
};

struct LinearMuscleSpec {
  LinearMuscle muscle;
  Side side = Side::Centre;
  std::string mirror;  // name of the partner on the other side, if any
  std::string region;  // restrict to this layout region, or empty
  bool operator==(const LinearMuscleSpec&) const = default;
};

struct SphincterSpec {
  SphincterMuscle muscle;
  std::string region;
  bool operator==(const SphincterSpec&) const = default;
};

// What a rotator turns: a region of one mesh, or a whole mesh (the lower teeth, the tongue).
struct RotatorTarget {
  std::string mesh;
  std::string region;  // empty: every vertex of the mesh at weight 1
  bool operator==(const RotatorTarget&) const = default;
};

// Skin a rotator carries along rather than turns: at the rotator's largest angle the region
// has moved by `offset`, in proportion below it. The jaw uses it to deepen the mouth's shallow
// pocket as it opens, so that the teeth show instead of a curtain of stretched lip lining.
struct RotatorSlide {
  std::string mesh;
  std::string region;  // empty: the whole mesh
  glm::vec3 offset{0.0f};
  bool operator==(const RotatorSlide&) const = default;
};

struct RotatorSpec {
  Rotator rotator;
  Side side = Side::Centre;
  std::string mirror;
  std::vector<RotatorTarget> targets;
  std::vector<RotatorSlide> slides;
  bool operator==(const RotatorSpec&) const = default;
};

struct MuscleLayout {
  std::filesystem::path file;
  std::string mesh;               // the face mesh muscles act on
  float symmetryX = 0.0f;         // the face's symmetry plane x = symmetryX
  std::vector<NamedRegion> regions;
  std::vector<LinearMuscleSpec> linear;
  std::vector<SphincterSpec> sphincters;
  std::vector<RotatorSpec> rotators;

  const NamedRegion* findRegion(const std::string& name) const;
  // The side a muscle or rotator is declared on (a sphincter, or a name not in the layout: the
  // centre).
  Side sideOf(const std::string& name) const;
};

// Reads a layout file. Parameters are checked (Rs < Rf, 0 < Ω < π, finite numbers, regions and
// mirror partners that exist); errors name the file and line.
Result<MuscleLayout> loadMuscleLayout(const std::filesystem::path& file);

// Builds the partner of every sided muscle and rotator that names a mirror not yet in the
// layout, by reflecting across x = symmetryX: a file holds one side of a symmetric face and
// the other follows it. Regions are mirrored too ("_left" ↔ "_right").
void mirrorPartners(MuscleLayout& layout);

// "x_left" ↔ "x_right"; other names are their own mirror.
std::string mirroredName(const std::string& name);
glm::vec3 mirrorPoint(const glm::vec3& p, float symmetryX);
// A region's shapes reflected across x = symmetryX (vertex lists and painted weights stay).
model::RegionDefinition mirrorRegionDefinition(model::RegionDefinition definition, float symmetryX);

}  // namespace avatara::face
