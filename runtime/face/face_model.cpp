#include "runtime/face/face_model.h"

#include "runtime/model/avatar.h"

namespace avatara::face {

Result<FaceModel> loadFaceModel(const model::Avatar& avatar) {
  const model::FaceFiles* files = nullptr;
  for (const model::Part& part : avatar.parts)
    if (!part.motion.face.empty()) files = &part.motion.face;
  if (!files) return errorAt(avatar.description.string(), "no part has a <face> naming its muscle layout");

  FaceModel face;
  AVATARA_TRY(layout, loadMuscleLayout(files->muscles));
  face.layout = std::move(layout);
  mirrorPartners(face.layout);
  AVATARA_TRY(rig, FaceRig::bind(face.layout, avatar));
  face.rig = std::move(rig);
  AVATARA_TRY(knowledge, loadFaceKnowledge(files->actionUnits, files->expressions, files->visemes));
  face.knowledge = std::move(knowledge);
  AVATARA_TRY(bound, BoundKnowledge::bind(face.knowledge, face.rig));
  face.bound = std::move(bound);
  return face;
}

}  // namespace avatara::face
