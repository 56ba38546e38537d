// Turning motion into what the database stores (NewClip): captured motion on any skeleton is
// retargeted onto the database's skeleton with its joint maps and resampled to its rate; an
// authored <gesture-clip> is sampled on that skeleton and comes annotated by its file.
// Reading the capture's file (BVH, or the formats assimp reads) is the caller's business.
#pragma once

#include <filesystem>
#include <string>

#include "motiondb/database.h"

namespace avatara::motiondb {

Result<NewClip> capturedClip(const Database& db, const std::filesystem::path& file, const body::Skeleton& source,
                             const body::Clip& clip);
Result<NewClip> authoredClip(const Database& db, const std::filesystem::path& file);

}  // namespace avatara::motiondb
