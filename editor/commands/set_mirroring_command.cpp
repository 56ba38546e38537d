#include "editor/commands/set_mirroring_command.h"

#include <algorithm>

#include "editor/document/avatar_document.h"

namespace avatara::editor {

namespace {

face::MuscleLayout withMirroring(const AvatarDocument& document, const std::string& name, bool mirrored) {
  face::MuscleLayout layout = document.layout();
  const auto index = document.linearIndex(name);
  if (!index) return layout;
  face::LinearMuscleSpec& spec = layout.linear[*index];
  const std::string partner = spec.mirror.empty() ? face::mirroredName(name) : spec.mirror;
  auto explicitPartner = std::find_if(layout.linear.begin(), layout.linear.end(),
                                      [&](const face::LinearMuscleSpec& m) { return m.muscle.name == partner; });
  if (mirrored) {
    if (spec.side == face::Side::Centre)
      spec.side = spec.muscle.insertion.x >= layout.symmetryX ? face::Side::Left : face::Side::Right;
    spec.mirror = partner;
    if (explicitPartner != layout.linear.end()) layout.linear.erase(explicitPartner);
  } else if (explicitPartner == layout.linear.end()) {
    // The derived partner, written out: the runtime's own mirror of the muscle, unlinked.
    face::MuscleLayout derived = layout;
    face::mirrorPartners(derived);
    for (face::LinearMuscleSpec& m : derived.linear)
      if (m.muscle.name == partner) {
        m.mirror.clear();
        spec.mirror.clear();
        layout.linear.push_back(m);
        break;
      }
  }
  return layout;
}

}  // namespace

SetMirroringCommand::SetMirroringCommand(AvatarDocument* document, const std::string& muscle, bool mirrored)
    : ReplaceLayoutCommand(document, withMirroring(*document, muscle, mirrored),
                           (mirrored ? QStringLiteral("Mirror %1") : QStringLiteral("Stop mirroring %1"))
                               .arg(QString::fromStdString(muscle))) {}

}  // namespace avatara::editor
