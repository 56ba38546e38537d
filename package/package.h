// The `.avatara` package: one SQLite file ("SQLite as an application file format") holding
// everything the runtime needs to play an avatar with nothing else installed — the description,
// its meshes in Avatara's own form (io/native_scene.h: welded, in the file's vertex order, the
// file's materials and textures embedded), the face's layout and knowledge bases, phoneme maps,
// behaviour rules, reading dictionaries, the skeleton template and joint maps, and optionally a
// motion database. Files are stored by content (a blob per distinct content, named by its
// XXH3-128) under entry names relative to the package; the description names only entries.
// docs/package.md documents the schema.
//
// A package is read by mounting it (core/mounted_files.h): its description is then the file
// <package>/avatar.xml, and everything it names is read from the package.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/data_path.h"
#include "runtime/core/result.h"

namespace avatara::io {
class MeshImporter;
}
namespace avatara::model {
struct Avatar;
}

namespace avatara::package {

inline constexpr std::int32_t kApplicationId = 0x41564154;  // "AVAT"
inline constexpr int kFormatVersion = 1;
inline constexpr const char* kExtension = ".avatara";
inline constexpr const char* kDescriptionEntry = "avatar.xml";
inline constexpr const char* kMotionDatabaseEntry = "motion/gestures.db";

struct Entry {
  std::string path;   // relative, '/'-separated
  std::string kind;   // description, mesh, face, skeleton, joint-maps, phonemes, behaviour-rules, reading, texture, motion-db
  std::string hash;   // XXH3-128 of the content, hex
  std::size_t bytes = 0;
};

struct PackageInfo {
  std::filesystem::path file;
  int formatVersion = 0;
  std::string avatarName, createdBy, createdAt;
  std::vector<Entry> entries;
  std::size_t contentBytes = 0;   // the distinct contents, as stored
};

using Progress = std::function<void(std::size_t done, std::size_t total)>;

struct PackOptions {
  std::optional<std::filesystem::path> motionDatabase;
  Progress progress;
};

// Packs the avatar `description` into `out`, written atomically (a killed export leaves no
// file, or a half one under another name that is removed, never a half package at `out`).
Result<PackageInfo> writePackage(const std::filesystem::path& description, const std::filesystem::path& out,
                                 const io::MeshImporter& importer, const DataSearchPath& searchPath, const PackOptions& options = {});

// Whether `file` is meant as a package: its name ends in .avatara, or it starts as an SQLite
// file does (a description is XML).
bool isPackageFile(const std::filesystem::path& file);

// The motion database a package carries, as the name it is read by (<package>/motion/gestures.db),
// once mounted; nothing for a package without one, or for a file that is no package.
std::optional<std::filesystem::path> packagedMotionDatabase(const std::filesystem::path& package);

// Opens and checks a package — an Avatara package (application_id), of a version this Avatara
// reads, whole (SQLite's quick check, every content's size and hash), every entry's name inside
// the package, the description naming only entries — and mounts it. Gives the mounted
// description, <package>/avatar.xml, to load like any description with an empty search path.
Result<std::filesystem::path> mountPackage(const std::filesystem::path& package);

// What a package holds (checked as mountPackage checks it; nothing is mounted).
Result<PackageInfo> readPackageInfo(const std::filesystem::path& package);

// Writes every entry out under `folder` (made if missing; refused if it holds anything), an
// editable avatar whose description is `folder`/avatar.xml. Gives the files written.
Result<std::vector<std::filesystem::path>> unpackPackage(const std::filesystem::path& package, const std::filesystem::path& folder);

// An avatar from a description or from a package (by isPackageFile): a package is mounted and
// its description loaded with no folder searched, so nothing outside it is read.
Result<model::Avatar> loadAvatar(const std::filesystem::path& file, const io::MeshImporter& importer, const DataSearchPath& searchPath);

}  // namespace avatara::package
