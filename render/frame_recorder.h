// Recording a performance: for each frame of a timeline, the caller's source evaluates the
// avatar at that time, the renderer draws it from the camera, and the sink takes the picture.
// One loop for `say`, `play`, the editor's export and the bench.
#pragma once

#include <cstddef>
#include <functional>

#include "render/camera.h"
#include "render/offscreen_renderer.h"
#include "runtime/core/result.h"
#include "runtime/fwd.h"

namespace avatara::render {

class FrameSink;

// How videos are smoothed unless asked otherwise: the post-process, which under llvmpipe costs
// a third of what 4x multisampling does for a picture between the two (bench_render; the
// numbers are in docs/performance.md).
inline constexpr DrawOptions::Antialias kVideoAntialias = DrawOptions::Antialias::PostProcess;
inline DrawOptions videoDrawOptions() {
  DrawOptions draw;
  draw.antialias = kVideoAntialias;
  return draw;
}

struct Timeline {
  double start = 0.0;  // time of frame 0
  double framesPerSecond = 30.0;
  std::size_t frames = 0;
  double timeOf(std::size_t frame) const { return start + double(frame) / framesPerSecond; }
};

// Fills `frame` with the avatar at time t.
using FrameSource = std::function<void(double t, model::AvatarFrame& frame)>;
// Called after each frame with (done, total).
using RecordingProgress = std::function<void(std::size_t done, std::size_t total)>;
// Asked before each frame: true stops the recording (a user's Cancel).
using RecordingCancelled = std::function<bool()>;

// `frame` is the storage the source fills (model::restFrame of the loaded avatar). The sink is
// finished after the last frame; an error at any frame stops the recording and is returned, as
// does a cancel — the sink then is not finished, so a file sink leaves no output.
Status recordFrames(OffscreenRenderer& renderer, const Camera& camera, const DrawOptions& draw, const Timeline& timeline,
                    const FrameSource& source,
                    model::AvatarFrame& frame, FrameSink& sink, const RecordingProgress& progress = {},
                    const RecordingCancelled& cancelled = {});

}  // namespace avatara::render
