// Video through the ffmpeg program: raw RGBA frames stream into its standard input through a
// pipe (no picture touches the disk), it encodes H.264 (and the speech as AAC) into a file
// beside the target, and the file is renamed into place when ffmpeg has finished cleanly.
#pragma once

#include <filesystem>
#include <memory>

#include "render/frame_sink.h"
#include "runtime/core/result.h"
#include "runtime/fwd.h"

namespace avatara::plugins {

struct VideoOptions {
  double framesPerSecond = 30.0;
  // The sound, optional. It starts `audioDelay` seconds into the video and is cut or padded
  // with silence to `duration` (frames / fps), so picture and sound end together.
  const speech::Speech* audio = nullptr;
  double audioDelay = 0.0;
  double duration = 0.0;
  // x264's speed/size trade-off (ultrafast … veryslow). veryfast: the encoder shares two
  // cores with a software renderer, and a figure on a plain background loses nothing to see
  // (BM_RecordVideo: 6-10 % more frames a second than medium).
  std::string preset = "veryfast";
};

// The container by the file's extension: .mp4, .mov or .mkv (H.264 with AAC sound in each);
// any other is refused rather than written as mp4 data under a wrong name.
bool isVideoFile(const std::filesystem::path& file);
inline constexpr const char* kVideoExtensions = ".mp4, .mov or .mkv";

// The first frame written fixes the size. Fails at once when ffmpeg cannot be started or the
// file's extension names no container this writes.
Result<std::unique_ptr<render::FrameSink>> openVideo(const std::filesystem::path& out, const VideoOptions& options);

}  // namespace avatara::plugins
