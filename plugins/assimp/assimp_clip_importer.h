// Clips from the formats assimp reads (FBX, glTF, Collada, ... and BVH): the scene's node tree
// as a skeleton (rest transforms from the nodes), its first animation sampled at the rate of
// its keys into the runtime's Clip, ready for retargeting like a BVH capture.
#pragma once

#include <filesystem>

#include "runtime/core/result.h"
#include "runtime/io/clip_importer.h"

namespace avatara::plugins {

using io::ImportedClip;

Result<ImportedClip> readClip(const std::filesystem::path& file);

// Every extension assimp reads, asked after the built-in BVH reader.
class AssimpClipImporter final : public io::ClipImporter {
 public:
  std::string name() const override { return "assimp"; }
  bool handles(const std::string& extension) const override;
  Result<ImportedClip> read(const std::filesystem::path& file) const override { return readClip(file); }
};

// The importers a program linking this plugin has: BVH, then assimp's formats.
io::ClipImporters clipImporters();

}  // namespace avatara::plugins
