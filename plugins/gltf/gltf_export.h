// glTF 2.0 binary (.glb) of an avatar, for engines and web players: the rig's skeleton under a
// root node `Armature` with Mixamo joint names (humanoid_skeleton.h), the skinned meshes with at
// most four normalised influences, the skin mesh split into a head that carries the muscle
// face's morph targets and a body that carries none (morph_targets.h), materials as glTF's
// metallic-roughness with the painted regions (lips, brows, the mouth's inside) as vertex
// colours. Written atomically, with tinygltf.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "plugins/gltf/morph_targets.h"
#include "plugins/gltf/performance_animation.h"
#include "runtime/core/result.h"
#include "runtime/io/exporter.h"
#include "runtime/fwd.h"

namespace avatara::gltf {

// What a VRM 1.0 file says of its avatar (VRMC_vrm's meta): who made it and what others may do
// with it. VRM requires a name, at least one author and a licence.
struct VrmMeta {
  std::string name;                  // default: the avatar's name
  std::vector<std::string> authors{"Avatara"};  // at least one
  std::string version;
  std::string copyright;
  std::string licenseUrl = "https://vrm.dev/licenses/1.0/";
  std::string avatarPermission = "onlyAuthor";      // onlyAuthor | onlySeparatelyLicensedPerson | everyone
  std::string commercialUsage = "personalNonProfit";  // personalNonProfit | personalProfit | corporation
  bool allowRedistribution = false;
  std::string modification = "prohibited";          // prohibited | allowModification | allowModificationRedistribution
};

struct GltfOptions {
  Progress progress;                     // baking the morph targets, the long part
  const BakedTargets* targets = nullptr;  // baked already (bakeTargets of the same avatar and face)
  // A performance to add as the file's animation, sampled with the same targets
  // (performance_animation.h); `targets` must then be given.
  const SampledPerformance* animation = nullptr;
  // VRM 1.0 instead of plain glTF: the skin bound anew in a T-pose, grounded at y = 0, with the
  // VRMC_vrm extension (vrm_extension.h). No animation then (VRM keeps those in .vrma files).
  const VrmMeta* vrm = nullptr;
};

// What was written, for `--json` and the tests.
struct GltfSummary {
  std::size_t meshes = 0, vertices = 0, triangles = 0, joints = 0, targets = 0, bytes = 0;
  std::vector<std::string> targetNames;
  std::vector<std::string> jointNames;
  std::vector<std::string> morphingMeshes;  // node names of the meshes with targets
  std::size_t animationFrames = 0, animatedJoints = 0;
};

// `face` may be null (an avatar without a muscle face exports without targets); the avatar needs
// a rig.
Result<GltfSummary> writeGlb(const model::Avatar& avatar, const face::FaceModel* face, const std::filesystem::path& file,
                             const GltfOptions& options = {});

// VRM 1.0 (`.vrm`): writeGlb with `options.vrm = &meta`.
Result<GltfSummary> writeVrm(const model::Avatar& avatar, const face::FaceModel* face, const std::filesystem::path& file,
                             const VrmMeta& meta, GltfOptions options = {});

// The same, as an io::Exporter for the registry (`.glb`).
class GlbExporter final : public io::Exporter {
 public:
  std::string name() const override { return "glb"; }
  bool handles(const std::string& extension) const override { return extension == ".glb"; }
  std::optional<std::string> missing(const io::ExportSubject& subject) const override;
  Status write(const io::ExportSubject& subject, const std::filesystem::path& file) const override;
};

}  // namespace avatara::gltf
