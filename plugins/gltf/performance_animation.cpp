#include "plugins/gltf/performance_animation.h"

#include <algorithm>
#include <cmath>

#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"
#include "runtime/pipeline/schedule.h"
#include "runtime/player/performance_player.h"

namespace avatara::gltf {

SampledPerformance samplePerformance(const model::Avatar& avatar, player::PerformancePlayer& performance, const face::FaceModel* face,
                                     const BakedTargets& baked, double fps, const Progress& progress) {
  SampledPerformance out;
  out.fps = fps;
  out.lead = performance.lead();
  // Frames 0 … n: the last at or past the end, so the mouth is seen closed when it stops.
  const std::size_t frames = performance.frameCount(fps) + 1;
  model::AvatarFrame frame = model::restFrame(avatar);
  for (std::size_t i = 0; i < frames; ++i) {
    performance.evaluate(performance.timeOfFrame(i, fps), frame);
    out.times.push_back(float(double(i) / fps));
    out.joints.push_back(performance.joints());
    out.eyeTurns.push_back({performance.eyeTurn(0), performance.eyeTurn(1)});
    if (face) {
      out.poses.push_back(performance.facePose());
      out.weights.push_back(channelWeights(baked, face->rig, performance.facePose()));
    }
    if (progress) progress(i + 1, frames);
  }
  const pipeline::Schedule& schedule = performance.schedule();
  for (const pipeline::ScheduledWord& w : schedule.words) out.words.push_back({w.text, 0, w.start + out.lead, w.end + out.lead});
  for (const speech::VisemeSegment& v : schedule.visemes)
    out.visemes.push_back({face ? oculusVisemeOf(*face, v.viseme) : "sil", v.viseme, v.start + out.lead, v.end + out.lead});
  return out;
}

std::vector<double> faceErrorPerFrame(const model::Avatar& avatar, const face::FaceModel& face, const BakedTargets& baked,
                                      const SampledPerformance& sampled) {
  std::vector<double> errors;
  model::AvatarFrame own = model::restFrame(avatar), blended = own;
  for (std::size_t i = 0; i < sampled.poses.size(); ++i) {
    face::evaluate(avatar, face.rig, sampled.poses[i], own);
    blendTargets(avatar, baked, sampled.weights[i], blended);
    errors.push_back(largestDistanceMillimetres(avatar, own, blended));
  }
  return errors;
}

}  // namespace avatara::gltf
