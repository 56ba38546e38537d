// Retargeting: a clip captured on one skeleton (CMU, Mixamo, ...) played on the biped. Joints
// are matched by a joint-name map (samples/skeletons/joint_maps.xml); each mapped bone is
// turned in world space so that it points where the source bone points, which corrects for
// the two rest poses (a T-pose capture on an A-pose mesh); unmapped joints follow their
// parents; the root's translation is scaled by the ratio of leg lengths so feet do not slide.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"

namespace avatara::body {

struct JointMap {
  std::string name;
  std::vector<std::pair<std::string, std::string>> joints;  // source name → target name
};

Result<std::vector<JointMap>> loadJointMaps(const std::filesystem::path& file);
// The same from the file's text (as a motion database keeps it).
Result<std::vector<JointMap>> parseJointMaps(std::string text, const std::string& nameForErrors);

// The map naming most joints of `source`, or null when none names its root's hips and two more.
const JointMap* chooseJointMap(const std::vector<JointMap>& maps, const Skeleton& source);

struct Retargeted {
  Clip clip;            // on the target skeleton
  float scale = 1.0f;   // target leg length / source leg length
  std::size_t mappedJoints = 0;
};

struct RetargetOptions {
  // Turn the whole performance about the vertical so that it starts facing +z, the way the
  // avatar faces, whatever direction the capture was made in.
  bool faceForward = true;
  // Where the capture faces in its first frame (on the floor, in the source's frame); without
  // it, where the root's rest +z points.
  std::optional<glm::vec3> forward;
  // Target leg / source leg; without it, measured from the rest poses' heights.
  std::optional<float> scale;
};

Result<Retargeted> retarget(const Skeleton& source, const Clip& clip, const Skeleton& target, const JointMap& map,
                            const RetargetOptions& options = {});

// World positions of a skeleton's joints in its rest pose.
std::vector<glm::vec3> restWorldPositions(const Skeleton& skeleton);

}  // namespace avatara::body
