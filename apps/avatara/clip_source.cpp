#include "apps/avatara/clip_source.h"

#include <filesystem>

#include "plugins/assimp/assimp_clip_importer.h"
#include "runtime/body/bvh.h"
#include "runtime/body/keyframe_clip.h"
#include "runtime/body/retarget.h"

namespace avatara::cli {

namespace fs = std::filesystem;

Result<motiondb::NewClip> readClipFor(const motiondb::Database& db, const std::string& file) {
  motiondb::NewClip out;
  out.name = fs::path(file).stem().string();
  out.source = fs::absolute(file).lexically_normal().string();
  AVATARA_TRY(hash, motiondb::hashFile(file));
  out.contentHash = hash;
  std::string extension = fs::path(file).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));

  if (extension == ".xml") {
    AVATARA_TRY(authored, body::loadKeyframedClip(file, db.skeleton(), db.framesPerSecond()));
    out.name = authored.clip.name;
    out.clip = std::move(authored.clip);
    out.annotation = motiondb::NewClip::Annotation{authored.function, authored.intensity, authored.phases};
    return out;
  }
  body::Skeleton source;
  body::Clip clip;
  if (extension == ".bvh") {
    AVATARA_TRY(motion, body::readBvh(file));
    clip = motion.toClip(out.name);
    source = std::move(motion.skeleton);
  } else {
    AVATARA_TRY(imported, plugins::readClip(file));
    source = std::move(imported.skeleton);
    clip = std::move(imported.clip);
  }
  AVATARA_TRY(maps, body::parseJointMaps(db.jointMaps(), db.file().string() + " (joint maps)"));
  const body::JointMap* map = body::chooseJointMap(maps, source);
  if (!map) return errorAt(file, "no joint map of the database names this skeleton's joints (root '" +
                                     (source.joints.empty() ? std::string() : source.joints[0].name) + "')");
  AVATARA_TRY(retargeted, body::retarget(source, clip, db.skeleton(), *map));
  out.clip = retargeted.clip.resampled(db.framesPerSecond());
  out.clip.name = out.name;
  return out;
}

}  // namespace avatara::cli
