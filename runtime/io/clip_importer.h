// The runtime's door for motion files: an importer reads a file into a skeleton and a clip,
// ready for retargeting. BVH is built in (our own parser); plugins register others (assimp:
// FBX, glTF, Collada, ...). Which importer reads a file is decided here, in one place, by its
// extension in any letter case.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"
#include "runtime/io/registry.h"

namespace avatara::io {

struct ImportedClip {
  body::Skeleton skeleton;
  body::Clip clip;
};

class ClipImporter {
 public:
  virtual ~ClipImporter() = default;
  virtual std::string name() const = 0;
  // Whether this importer reads files with this extension (lower case, with the dot: ".fbx").
  virtual bool handles(const std::string& extension) const = 0;
  virtual Result<ImportedClip> read(const std::filesystem::path& file) const = 0;
};

// Registered later means asked later: the first importer that reads an extension wins.
class ClipImporters : public Registry<ClipImporter> {
 public:
  // BVH only; plugins add theirs.
  ClipImporters();
  // Reads with the importer chosen for the file, or says which importers there are.
  Result<ImportedClip> read(const std::filesystem::path& file) const;
};

}  // namespace avatara::io
