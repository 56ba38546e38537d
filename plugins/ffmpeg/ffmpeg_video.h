// Video through the ffmpeg program: raw RGBA frames stream into its standard input through a
// pipe (no picture touches the disk), it encodes H.264 (and the speech as AAC) into an mp4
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
  // x264's speed/size trade-off (ultrafast … veryslow).
  std::string preset = "medium";
};

// The first frame written fixes the size. Fails at once when ffmpeg cannot be started.
Result<std::unique_ptr<render::FrameSink>> openVideo(const std::filesystem::path& out, const VideoOptions& options);

}  // namespace avatara::plugins
