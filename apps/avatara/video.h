// Frames on disk (frame_00000.png, ...) and, optionally, a WAV become an H.264/AAC mp4 through
// the ffmpeg command. The video is encoded beside its target and renamed into place, so a
// failure leaves no half-written file.
#pragma once

#include <filesystem>
#include <string>

#include "runtime/core/result.h"

namespace avatara::cli {

inline constexpr const char* kFramePattern = "frame_%05d.png";
std::string frameName(std::size_t index);

Status encodeVideo(const std::filesystem::path& frames, double framesPerSecond, const std::filesystem::path& audio,
                   const std::string& out);

}  // namespace avatara::cli
