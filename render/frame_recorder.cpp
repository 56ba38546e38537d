#include "render/frame_recorder.h"

#include "render/frame_sink.h"
#include "render/offscreen_renderer.h"

namespace avatara::render {

Status recordFrames(OffscreenRenderer& renderer, const Camera& camera, const DrawOptions& draw, const Timeline& timeline,
                    const FrameSource& source,
                    model::AvatarFrame& frame, FrameSink& sink, const RecordingProgress& progress,
                    const RecordingCancelled& cancelled) {
  for (std::size_t f = 0; f < timeline.frames; ++f) {
    if (cancelled && cancelled()) return Error{"the recording was cancelled"};
    source(timeline.timeOf(f), frame);
    AVATARA_TRY(image, renderer.render(frame, camera, draw));
    AVATARA_CHECK(sink.write(image));
    if (progress) progress(f + 1, timeline.frames);
  }
  return sink.finish();
}

}  // namespace avatara::render
