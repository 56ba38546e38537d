// A performance sampled for the live-help page, as one binary WebSocket message: a JSON header,
// then float32 arrays the page views in place, then the sentence's WAV. The page applies each
// frame to the exported .glb's own nodes and morph targets (the same skeleton and targets the
// export writes), on the audio's clock.
//
//   u32 headerBytes (little-endian) | header JSON, space-padded to a multiple of 4 |
//   rotations  f32 [frames][joints][4]   (x y z w, each joint's local rotation)
//   translations f32 [frames][translated][3]   (metres, local)
//   weights    f32 [frames][targets]
//   WAV bytes (audioBytes of them; none for a behaviour clip)
//
// Header: {type, answer, index, text, fps, frames, lead, duration, joints: [node names],
// translated: [node names], targets: [indices into the file's target list], words: [{text,
// start, end}], audioBytes, behaviour (for a clip: idle, listening, thinking)}. Only what moves
// is sent: joints that turn, targets that are ever non-zero.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "plugins/gltf/joint_tracks.h"
#include "plugins/gltf/performance_animation.h"

namespace avatara::livehelp {

struct PacketInfo {
  std::string type = "sentence";  // or "clip"
  std::uint32_t answer = 0, index = 0;
  std::string text, behaviour;
};

struct RestPose {
  std::vector<std::string> names;        // the exported joints' node names
  std::vector<gltf::LocalTransform> locals;  // their rest transforms, as the .glb's nodes hold them
};

RestPose restPose(const gltf::HumanoidSkeleton& skeleton, float metresPerUnit);

std::string clipPacket(const PacketInfo& info, const gltf::SampledPerformance& sampled, const gltf::JointTracks& tracks,
                       const RestPose& rest, const std::string& wav);

}  // namespace avatara::livehelp
