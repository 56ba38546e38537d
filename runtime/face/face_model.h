// The head's motion model, loaded: the muscle layout named by the avatar description, bound to
// the avatar's meshes, and the knowledge bases compiled against it.
#pragma once

#include "runtime/core/result.h"
#include "runtime/face/bound_knowledge.h"
#include "runtime/face/face_blend.h"
#include "runtime/face/face_knowledge.h"
#include "runtime/face/face_rig.h"
#include "runtime/face/muscle_layout.h"
#include "runtime/fwd.h"

namespace avatara::face {

struct FaceModel {
  MuscleLayout layout;
  FaceRig rig;
  FaceKnowledge knowledge;
  BoundKnowledge bound;  // the knowledge compiled against the rig, for blending by index
};

// Finds the part with a <face> (the head), loads its files, mirrors left muscles to the right
// and binds the rig. Errors name the file and line at fault.
Result<FaceModel> loadFaceModel(const model::Avatar& avatar);

}  // namespace avatara::face
