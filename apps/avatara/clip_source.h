// Reading a motion file into what the motion database stores: an authored gesture
// (<gesture-clip> XML, annotated by its file), a BVH capture, or anything assimp reads,
// retargeted onto the database's skeleton with its joint maps and resampled to its rate.
#pragma once

#include <string>

#include "motiondb/database.h"

namespace avatara::cli {

Result<motiondb::NewClip> readClipFor(const motiondb::Database& db, const std::string& file);

}  // namespace avatara::cli
