// A small motion database made in code, once per process, for targets that need one to work
// on: a nine-joint chain, a four-second clip cut into units, and an authored greeting.
#pragma once

#include <cmath>

#include "fuzz/fuzz_support.h"
#include "motiondb/database.h"

namespace avatara::fuzz {

inline const std::filesystem::path& smallDatabase() {
  static const std::filesystem::path file = [] {
    const std::filesystem::path f = scratch() / "small.db";
    std::error_code ec;
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(f.string() + suffix, ec);
    body::Skeleton skeleton;
    for (const char* name : {"pelvis", "spine", "chest", "neck", "head", "shoulder_left", "upper_arm_left", "forearm_left", "hand_left"}) {
      body::Joint j;
      j.name = name;
      j.parent = int(skeleton.joints.size()) - 1;
      j.offset = {0.0f, 0.1f, 0.0f};
      skeleton.joints.push_back(j);
    }
    auto db = motiondb::Database::create(f, "chain", skeleton, {});
    if (!db) broken("cannot make the small database: " + db.error().message);
    const auto clip = [&](int frames, float speed) {
      body::Clip c;
      c.jointCount = skeleton.size();
      for (int t = 0; t < frames; ++t)
        for (std::size_t j = 0; j < skeleton.size(); ++j) {
          body::JointPose p;
          p.translation = skeleton.joints[j].offset;
          p.rotation = glm::angleAxis(0.6f * std::sin(speed * float(t) / 30.0f + float(j)), glm::vec3(0, 0, 1));
          c.poses.push_back(p);
        }
      return c;
    };
    motiondb::NewClip captured{"capture", "capture.bvh", "hash-capture", clip(120, 4.0f), std::nullopt, {}};
    motiondb::NewClip wave{"wave", "wave.xml", "hash-wave", clip(45, 9.0f), motiondb::NewClip::Annotation{"greeting", 1.0f, {{"stroke", 0.7f}}}, {}};
    for (const motiondb::NewClip* c : {&captured, &wave})
      if (auto imported = db->importClip(*c); !imported) broken("cannot fill the small database: " + imported.error().message);
    return f;
  }();
  return file;
}

}  // namespace avatara::fuzz
