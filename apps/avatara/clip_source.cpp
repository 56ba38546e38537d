#include "apps/avatara/clip_source.h"

#include <filesystem>

#include "motiondb/clip_import.h"
#include "plugins/assimp/assimp_clip_importer.h"
#include "runtime/body/bvh.h"

namespace avatara::cli {

namespace fs = std::filesystem;

Result<motiondb::NewClip> readClipFor(const motiondb::Database& db, const std::string& file) {
  std::string extension = fs::path(file).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".xml") return motiondb::authoredClip(db, file);
  // BVH through our own parser; FBX, glTF, Collada and the rest through assimp.
  if (extension == ".bvh") {
    AVATARA_TRY(motion, body::readBvh(file));
    return motiondb::capturedClip(db, file, motion.skeleton, motion.toClip(fs::path(file).stem().string()));
  }
  AVATARA_TRY(imported, plugins::readClip(file));
  return motiondb::capturedClip(db, file, imported.skeleton, imported.clip);
}

}  // namespace avatara::cli
