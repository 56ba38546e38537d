// The muscle face's files: a muscle layout, action units, expressions, visemes. The first byte
// picks the kind; the others come from the sample. What loads is written out and loads again.
#include "fuzz/fuzz_support.h"
#include "runtime/face/face_knowledge.h"
#include "runtime/face/knowledge_writer.h"
#include "runtime/face/muscle_layout.h"
#include "runtime/face/muscle_layout_writer.h"

using namespace avatara;

namespace {

std::filesystem::path sample(const char* name) { return fuzz::sourcePath(std::string("samples/avatars/makehuman/face/") + name); }

}  // namespace

extern "C" int AVATARA_FUZZ_ENTRY(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int kind = data[0] % 4;
  const std::string_view text = fuzz::bytesOf(data + 1, size - 1);
  if (kind == 0) {
    auto layout = face::loadMuscleLayout(fuzz::writeInput(text, "muscles.xml"));
    fuzz::note(layout);
    if (!layout) return 0;
    face::MuscleLayout mirrored = *layout;
    face::mirrorPartners(mirrored);
    auto again = face::loadMuscleLayout(fuzz::writeInput(face::formatMuscleLayout(*layout), "written.xml"));
    if (!again) fuzz::broken("a muscle layout Avatara wrote does not load: " + again.error().message);
    if (again->linear.size() != layout->linear.size() || again->sphincters.size() != layout->sphincters.size() ||
        again->rotators.size() != layout->rotators.size())
      fuzz::broken("the muscle layout read back has other muscles");
    return 0;
  }
  std::filesystem::path files[3] = {sample("action_units.xml"), sample("expressions.xml"), sample("visemes.xml")};
  files[kind - 1] = fuzz::writeInput(text, kind == 1 ? "action_units.xml" : kind == 2 ? "expressions.xml" : "visemes.xml");
  auto knowledge = face::loadFaceKnowledge(files[0], files[1], files[2]);
  fuzz::note(knowledge);
  if (!knowledge) return 0;
  if (kind == 2) {
    files[1] = fuzz::writeInput(face::formatExpressions(knowledge->expressions), "written.xml");
    auto again = face::loadFaceKnowledge(files[0], files[1], files[2]);
    if (!again) fuzz::broken("expressions Avatara wrote do not load: " + again.error().message);
    if (again->expressions.size() != knowledge->expressions.size()) fuzz::broken("expressions read back differ");
  } else if (kind == 3) {
    files[2] = fuzz::writeInput(face::formatVisemes(knowledge->visemes), "written.xml");
    auto again = face::loadFaceKnowledge(files[0], files[1], files[2]);
    if (!again) fuzz::broken("visemes Avatara wrote do not load: " + again.error().message);
  }
  return 0;
}
