// A face posed by action units and measured against its rest, as the face suites look at it.
#pragma once

#include "runtime/face/face_metrics.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::test {

struct Posed {
  model::AvatarFrame rest, frame;
  face::FaceMeasurements measured;
};

inline Posed pose(const model::Avatar& avatar, const face::FaceModel& face, const face::ActionUnitWeights& units) {
  face::FaceBlend blend(face.rig, face.bound);
  blend.addActionUnits(units);
  Posed p{model::restFrame(avatar), model::restFrame(avatar), {}};
  face::evaluate(avatar, face.rig, blend.pose(), p.frame);
  p.measured = face::measure(avatar, face, p.rest, p.frame);
  return p;
}

}  // namespace avatara::test
