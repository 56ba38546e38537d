#include "motiondb/clip_import.h"

#include "runtime/body/keyframe_clip.h"
#include "runtime/body/retarget.h"
#include "runtime/body/skeleton_mapping.h"

namespace avatara::motiondb {

namespace {

Result<NewClip> described(const std::filesystem::path& file) {
  NewClip out;
  out.name = file.stem().string();
  out.source = std::filesystem::absolute(file).lexically_normal().string();
  AVATARA_TRY(hash, hashFile(file));
  out.contentHash = hash;
  return out;
}

}  // namespace

Result<NewClip> capturedClip(const Database& db, const std::filesystem::path& file, const body::Skeleton& source,
                             const body::Clip& clip, const body::MappingOverrides& overrides) {
  AVATARA_TRY(out, described(file));
  AVATARA_TRY(maps, body::parseJointMaps(db.jointMaps(), db.file().string() + " (joint maps)"));
  auto capture = body::retargetCapture(source, clip, db.skeleton(), maps, overrides);
  if (!capture) return errorAt(file.string(), capture.error().message);
  out.clip = capture->retargeted.clip.resampled(db.framesPerSecond());
  out.clip.name = out.name;
  return out;
}

Result<NewClip> authoredClip(const Database& db, const std::filesystem::path& file) {
  AVATARA_TRY(out, described(file));
  AVATARA_TRY(authored, body::loadKeyframedClip(file, db.skeleton(), db.framesPerSecond()));
  out.name = authored.clip.name;
  out.clip = std::move(authored.clip);
  out.annotation = NewClip::Annotation{authored.function, authored.intensity, authored.phases};
  return out;
}

Result<NewClip> clipFromFile(const Database& db, const std::filesystem::path& file, const io::ClipImporters& importers,
                             const body::MappingOverrides& overrides) {
  if (io::lowerExtension(file) == ".xml") return authoredClip(db, file);
  AVATARA_TRY(imported, importers.read(file));
  return capturedClip(db, file, imported.skeleton, imported.clip, overrides);
}

}  // namespace avatara::motiondb
