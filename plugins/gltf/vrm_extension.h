// VRM 1.0's `VRMC_vrm` extension for an exported avatar: the humanoid map from the Mixamo-named
// joints to VRM's bones, the meta (name, authors, licence), the expression presets bound to the
// morph targets (aa ih ou ee oh from the Oculus visemes, blinks from ARKit's, happy angry sad
// relaxed surprised from the knowledge base's expressions) with every other expression as a
// custom one, and a look-at through the eye joints. Private to the plugin (it speaks tinygltf).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <tiny_gltf.h>

#include "plugins/gltf/gltf_export.h"

namespace avatara::gltf {

struct VrmInputs {
  const VrmMeta* meta = nullptr;
  std::string avatarName;
  std::vector<std::pair<std::string, int>> joints;  // Mixamo name, node
  std::vector<int> morphingNodes;
  std::vector<std::string> targetNames;             // in the order every morphing mesh lists them
  glm::vec3 lookAtOffset{0.0f};                     // from the head joint to between the eyes, metres
};

// The VRM 1.0 name of a Mixamo joint ("LeftForeArm" → "leftLowerArm"), or "" if VRM has none.
std::string vrmBoneName(const std::string& mixamoName);

tinygltf::Value vrmExtension(const VrmInputs& inputs);

}  // namespace avatara::gltf
