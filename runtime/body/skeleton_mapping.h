// Which joint of a captured skeleton is which limb of the avatar's, whatever convention the
// exporter followed. Names are matched against the joint maps' conventions (CMU, Mixamo, Unity
// humanoid, MakeHuman/Poser, Biovision, Rokoko, Perception Neuron...) case- and
// separator-insensitively; where no convention names every limb, the limbs are read from the
// hierarchy itself: the pelvis where the tree first branches, the legs the chains that leave
// it, the spine the branch that goes on to the head, the arms the chains that leave the spine,
// each limb's joints told apart by their bones' lengths and its side by its name or by where
// it lies. The up axis comes from the pose (head above feet), the unit from the legs' length.
// A skeleton without the limbs a body needs is refused, naming what was found.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "runtime/body/retarget.h"

namespace avatara::body {

struct MappingOverrides {
  std::optional<glm::vec3> up;               // the source's up axis (a unit axis: +z for a Z-up file)
  std::optional<float> metresPerUnit;        // 0.01 for centimetres
};

struct SkeletonReading {
  std::string convention = "unknown";  // the joint map whose names fit best
  std::size_t conventionJoints = 0;    // how many of its names the skeleton has
  bool byStructure = false;            // limbs read from the hierarchy (no convention named them all)
  std::string upAxis = "+y";           // "+y", "+z", "-x"...
  bool upGiven = false;                // from MappingOverrides rather than the pose
  glm::quat toYUp{1, 0, 0, 0};         // the turn taking the source's up onto +y
  std::string unit = "unknown";        // "m", "cm", "mm", "inch", or unknown
  float metresPerUnit = 0.0f;          // 0: unknown
  float legLength = 0.0f;              // thigh and shin bones, in the source's units
  JointMap map;                        // source joint (its exact name) → target joint
  std::vector<std::string> missing;    // limbs of a body not found ("left arm")
  std::vector<std::string> leftOver;   // source joints mapped to nothing (end sites aside)
  std::vector<std::string> notes;      // what was guessed ("sides from where the limbs lie")
  // The rest pose says nothing (every bone along one line: a zero pose): the first frame is
  // taken as the rest the motion is measured from.
  bool restFromFirstFrame = false;
};

// `clip` (may be null) helps when the rest pose says nothing (every bone along one axis): its
// first frame is read instead. `target` is the avatar's biped (empty: the biped's names, unchecked). An error when the skeleton lacks
// the limbs a body needs (pelvis, spine to head, two arms, two legs), naming the convention
// found, the limbs missing and the joints left over.
Result<SkeletonReading> readSkeleton(const Skeleton& source, const Clip* clip, const std::vector<JointMap>& maps,
                                     const Skeleton& target, const MappingOverrides& overrides = {});

// The skeleton and clip turned so that `toYUp` takes their up onto +y (offsets, rest and posed
// rotations, the roots' travel).
void turnUpright(Skeleton& skeleton, Clip& clip, const glm::quat& toYUp);

// The skeleton's rest made the clip's first frame (identity rest rotations, offsets the
// frame's bones), the clip re-expressed from it; every frame's joints stay where they were.
void restFromFirstFrame(Skeleton& skeleton, Clip& clip);

struct CaptureRetarget {
  SkeletonReading reading;
  Retargeted retargeted;
};

// A capture onto the biped: read, turned upright, retargeted with legs' scale and facing from
// the reading.
Result<CaptureRetarget> retargetCapture(const Skeleton& source, const Clip& clip, const Skeleton& target,
                                        const std::vector<JointMap>& maps, const MappingOverrides& overrides = {},
                                        RetargetOptions options = {});

// "LeftUpLeg", "left_up_leg", "mixamorig:LeftUpLeg" → "leftupleg" (the exporter's prefix and
// separators gone, lowercase).
std::string foldedJointName(const std::string& name);

}  // namespace avatara::body
