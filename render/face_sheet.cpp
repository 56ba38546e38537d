#include "render/face_sheet.h"

#include <utility>
#include <vector>

#include "render/contact_sheet.h"
#include "render/offscreen_renderer.h"
#include "runtime/face/face_model.h"
#include "runtime/model/avatar.h"
#include "runtime/model/avatar_frame.h"

namespace avatara::render {

std::optional<FaceSheet> faceSheetFromString(const std::string& text) {
  if (text == "expressions") return FaceSheet::Expressions;
  if (text == "visemes") return FaceSheet::Visemes;
  return std::nullopt;
}

Result<Image> drawFaceSheet(OffscreenRenderer& renderer, const model::Avatar& avatar, const face::FaceModel& face, FaceSheet sheet,
                            const Camera& camera, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<std::pair<std::string, face::FacePose>> poses;
  face::FaceBlend blend(face.rig, face.bound);
  if (sheet == FaceSheet::Expressions) {
    poses.emplace_back("neutral", face.rig.neutral());
    for (std::size_t e = 0; e < face.knowledge.expressions.size(); ++e) {
      blend.clear();
      blend.addExpression(e);
      poses.emplace_back(face.knowledge.expressions[e].name, blend.pose());
    }
  } else {
    for (std::size_t i = 0; i < face.knowledge.visemes.size(); ++i) {
      const face::Viseme& v = face.knowledge.visemes[i];
      blend.clear();
      blend.addViseme(i);
      poses.emplace_back(std::to_string(v.id) + "  " + v.name + "  /" + v.english + "/", blend.pose());
    }
  }
  model::AvatarFrame frame = model::restFrame(avatar);
  std::vector<SheetCell> cells;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    face::evaluate(avatar, face.rig, poses[i].second, frame);
    AVATARA_TRY(image, renderer.render(frame, camera));
    cells.push_back({std::move(image), poses[i].first});
    if (progress) progress(i + 1, poses.size());
  }
  const bool visemes = sheet == FaceSheet::Visemes;
  return composeContactSheet(cells, visemes ? 5 : 10,
                             avatar.name + " — " + (visemes ? "the 20 visemes (paper, Table 1)" : "expressions"));
}

}  // namespace avatara::render
