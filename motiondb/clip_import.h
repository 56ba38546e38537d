// Turning motion into what the database stores (NewClip): captured motion on any skeleton is
// retargeted onto the database's skeleton with its joint maps and resampled to its rate; an
// authored <gesture-clip> is sampled on that skeleton and comes annotated by its file.
// A capture's file is read by the clip importer chosen for it (runtime/io/clip_importer.h).
#pragma once

#include <filesystem>
#include <string>

#include "motiondb/database.h"
#include "runtime/body/skeleton_mapping.h"
#include "runtime/io/clip_importer.h"

namespace avatara::motiondb {

// `overrides`: the capture's up axis and unit when its pose and legs say otherwise than it means.
Result<NewClip> capturedClip(const Database& db, const std::filesystem::path& file, const body::Skeleton& source,
                             const body::Clip& clip, const body::MappingOverrides& overrides = {});
Result<NewClip> authoredClip(const Database& db, const std::filesystem::path& file);

// Any motion file: an authored gesture (.xml, any case), else a capture read by `importers`.
Result<NewClip> clipFromFile(const Database& db, const std::filesystem::path& file, const io::ClipImporters& importers,
                             const body::MappingOverrides& overrides = {});

}  // namespace avatara::motiondb
