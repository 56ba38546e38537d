// Avatara's own mesh file (`.amesh`): an imported scene — meshes exactly as the runtime holds
// them (welded, in the file's vertex order, normals, corner texture coordinates) and the
// materials they came with, textures embedded — so that a package plays without the importer
// or the data package the mesh came from, and loads without parsing Collada. Little-endian
// binary; every count is checked against the bytes that remain, so a damaged file is an error
// naming it, never a crash.
#pragma once

#include <filesystem>
#include <string>

#include "runtime/core/result.h"
#include "runtime/io/mesh_importer.h"

namespace avatara::io {

inline constexpr const char* kNativeSceneExtension = ".amesh";

bool isNativeScene(const std::filesystem::path& file);

// Textures a material names by file are read and embedded.
Result<std::string> encodeNativeScene(const ImportedScene& scene);
Result<ImportedScene> decodeNativeScene(const std::string& bytes, const std::filesystem::path& file);
// Read through readFileBounded (so from a package too).
Result<ImportedScene> readNativeScene(const std::filesystem::path& file);

}  // namespace avatara::io
