// Where recorded frames go: a video encoder (plugins/ffmpeg), a folder of PNGs, or anything
// else that takes pictures one after another. A sink writes nothing visible until finish()
// succeeds; destroyed unfinished, it leaves no partial output behind.
#pragma once

#include <filesystem>
#include <memory>

#include "render/image.h"
#include "runtime/core/result.h"

namespace avatara::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Every frame has the size of the first.
  virtual Status write(const Image& frame) = 0;
  virtual Status finish() = 0;
};

// frame_00000.png, frame_00001.png, ... in a folder (made if missing).
Result<std::unique_ptr<FrameSink>> pngFolder(const std::filesystem::path& folder);

}  // namespace avatara::render
