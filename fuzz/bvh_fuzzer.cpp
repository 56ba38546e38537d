// BVH: any bytes are read or refused; what is read, written back and read again, is the same
// motion to the bit (the writer's numbers are shortest round-trip forms). What is read is then
// mapped onto the biped (convention, limbs from the hierarchy, up axis, unit) and retargeted,
// or refused.
#include <cstring>

#include "fuzz/fuzz_support.h"
#include "runtime/body/bvh.h"
#include "runtime/body/skeleton_mapping.h"

using namespace avatara;

extern "C" int AVATARA_FUZZ_ENTRY(const std::uint8_t* data, std::size_t size) {
  body::BvhLimits limits;
  limits.maxFrames = 100000;
  auto motion = body::parseBvh(fuzz::bytesOf(data, size), "fuzz.bvh", limits);
  if (!motion) return 0;
  const body::Clip clip = motion->toClip("fuzz");
  if (clip.frameCount() != motion->frameCount && motion->skeleton.size() > 0) fuzz::broken("toClip lost frames");
  const std::string written = body::formatBvh(*motion);
  auto again = body::parseBvh(written, "written.bvh", limits);
  if (!again) fuzz::broken("a BVH Avatara wrote does not read back: " + again.error().message);
  if (again->frameCount != motion->frameCount || again->frameTime != motion->frameTime ||
      again->values.size() != motion->values.size() || again->skeleton.size() != motion->skeleton.size() ||
      again->channels != motion->channels)
    fuzz::broken("the BVH read back has another shape");
  if (!motion->values.empty() &&
      std::memcmp(again->values.data(), motion->values.data(), motion->values.size() * sizeof(float)) != 0)
    fuzz::broken("the BVH read back has other channel values");
  for (std::size_t j = 0; j < motion->skeleton.size(); ++j) {
    const body::Joint &a = motion->skeleton.joints[j], &b = again->skeleton.joints[j];
    if (a.name != b.name || a.parent != b.parent || a.offset != b.offset || a.endSite != b.endSite)
      fuzz::broken("joint " + a.name + " reads back differently");
  }
  static const std::vector<body::JointMap> maps = [] {
    auto loaded = body::loadJointMaps(fuzz::sourcePath("samples/skeletons/joint_maps.xml"));
    return loaded ? std::move(loaded).value() : std::vector<body::JointMap>{};
  }();
  if (!motion->skeleton.joints.empty() && clip.frameCount() <= 2000) {
    body::Skeleton biped;  // the biped's names, unchecked: the reading alone
    fuzz::note(body::readSkeleton(motion->skeleton, &clip, maps, biped));
  }
  return 0;
}
