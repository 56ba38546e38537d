#include "runtime/io/clip_importer.h"

#include "runtime/body/bvh.h"

namespace avatara::io {

namespace {

class BvhImporter final : public ClipImporter {
 public:
  std::string name() const override { return "bvh"; }
  bool handles(const std::string& extension) const override { return extension == ".bvh"; }
  Result<ImportedClip> read(const std::filesystem::path& file) const override {
    AVATARA_TRY(motion, body::readBvh(file));
    ImportedClip out;
    out.skeleton = motion.skeleton;
    out.clip = motion.toClip(file.stem().string());
    return out;
  }
};

}  // namespace

ClipImporters::ClipImporters() { add(std::make_unique<BvhImporter>()); }

Result<ImportedClip> ClipImporters::read(const std::filesystem::path& file) const {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return errorAt(file.string(), "is a folder, not a clip");
  const ClipImporter* importer = forFile(file);
  if (!importer) return errorAt(file.string(), "no importer reads '" + file.extension().string() + "' files (registered: " + names() + ")");
  return importer->read(file);
}

}  // namespace avatara::io
