// Levels of detail (the paper: "our avatars have a degraded level of detail at the request of
// real-time rendering"). A level is the same avatar with coarser meshes over the same surfaces;
// the simplification itself is the OpenMesh plugin's (plugins/openmesh/levels_of_detail.h).
// What lives here is what makes a coarser mesh a drop-in replacement: everything tied to the
// old vertices carried over to the new ones, and the choice of level by size on screen.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/geometry/mesh.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::model {

// The levels Avatara makes: the share of each simplified mesh's triangles kept.
inline constexpr std::array<float, 4> kLevelShares = {1.0f, 0.5f, 0.25f, 0.1f};

// The vertices of `mesh` that a simplification must keep where they are: those a landmark
// stands on (mouth corners, lip centres, lids — what the face's measures and the cameras read).
std::vector<bool> pinnedVertices(const Avatar& avatar, const std::string& mesh);

// Replaces the geometry of mesh `id` with `coarser`, a mesh over the same surface, and carries
// over what was tied to the old vertices, each from the nearest point of the old surface
// (barycentric): regions (shapes are evaluated afresh; painted weights and vertex lists are
// interpolated), landmarks (snapped to the nearest new vertex), the rig's or a shell's skin
// weights (blended, the strongest four kept, normalised). Muscle layouts are defined in space
// and bind to any topology, so the face needs nothing. A mesh the mass-spring model moves is
// refused: its particles are tied to its vertices.
Status replaceMeshGeometry(Avatar& avatar, const std::string& id, geometry::Mesh coarser);

// Keeps `share` of the strands of a dynamic mesh (hair), spread evenly over them, and widens each
// kept ribbon by 1/√share, capped at 2.5, so that the fewer strands cover about as much of the
// head. A strand is what the springs join. Everything tied to the particles follows: springs,
// the static partition, the pull's shape, and the vertices. Returns the strands kept. A mesh of
// fewer than 8 pieces (a scarf) is left whole.
Result<std::size_t> thinStrands(Avatar& avatar, const std::string& id, float share);

// How a level departs from the full mesh, in the mesh's units: `rest`, the farthest a vertex of the
// full mesh lies from the level's surface; `motion`, the largest difference between a full
// vertex's displacement and that of the nearest point of the level's surface (its corners'
// displacements blended), for the same pose of both.
struct SurfaceDeviation {
  float rest = 0.0f;
  float motion = 0.0f;
};
// Over `vertices` of the full mesh (all when empty: a level drops the skin under the clothes,
// so compare where it shows, e.g. the head region's vertices).
SurfaceDeviation surfaceDeviation(const geometry::Mesh& full, std::span<const glm::vec3> fullMoved,
                                  const geometry::Mesh& level, std::span<const glm::vec3> levelMoved,
                                  std::span<const std::uint32_t> vertices = {});

// For each mesh of a level (in frame order), the vertex of the full avatar's mesh that each of
// its vertices is (a level's vertices are the full mesh's own; for any other mesh over the same
// surface, the nearest); empty where the mesh was kept whole. A frame evaluated on the full
// avatar is then drawn on the level by gathering (the editor keeps editing the full mesh).
struct LevelMap {
  std::vector<std::vector<std::uint32_t>> vertexOf;
};
LevelMap mapLevel(const Avatar& full, const Avatar& level);
// `level` from model::restFrame of the level; `full` of the full avatar.
void gatherFrame(const LevelMap& map, const AvatarFrame& full, AvatarFrame& level);

// Picks a level from the avatar's height on screen, in pixels: the finest level while the
// avatar is at least `minimumHeight[level]` tall, with a margin either way around each
// threshold so that an avatar hovering at one does not flicker between two levels.
class LevelSelector {
 public:
  // Heights below which each level after the first is chosen over the one before; descending.
  static constexpr std::array<float, kLevelShares.size() - 1> kDefaultThresholds = {1600.0f, 800.0f, 400.0f};

  explicit LevelSelector(std::vector<float> thresholds = {kDefaultThresholds.begin(), kDefaultThresholds.end()},
                         float hysteresis = 0.1f);

  // The level for this frame's height; remembers it for the next call.
  std::size_t select(float projectedHeight);
  std::size_t current() const { return current_; }
  std::size_t levelCount() const { return thresholds_.size() + 1; }

 private:
  std::vector<float> thresholds_;
  float hysteresis_;
  std::size_t current_ = 0;
  bool started_ = false;
};

}  // namespace avatara::model
