#include "runtime/player/body_language.h"

#include <algorithm>
#include <set>

namespace avatara::player {

Result<BodyLanguage> realiseGestures(const motion::UnitLibrary& library, const pipeline::Schedule& schedule, double duration) {
  BodyLanguage out;
  out.skeleton = library.skeleton();
  std::vector<motion::GestureRequest> requests;
  std::set<std::string> skipped;
  for (const pipeline::ScheduledMovement& g : schedule.gestures) {
    if (library.unitsFor(g.kind).empty()) {
      if (skipped.insert(g.kind).second) out.skipped.push_back(g.kind);
      continue;
    }
    requests.push_back({g.kind, g.intensity, g.stroke});
  }
  std::stable_sort(requests.begin(), requests.end(), [](const auto& a, const auto& b) { return a.stroke < b.stroke; });
  if (!requests.empty()) {
    // The quickest natural preparation among the first gesture's units.
    double prepare = 1e9;
    for (const motion::UnitInfo& u : library.unitsFor(requests.front().function))
      prepare = std::min(prepare, double(u.phases.stroke) / double(library.framesPerSecond()));
    out.lead = std::max(0.0, prepare - requests.front().stroke);
    for (auto& r : requests) r.stroke += out.lead;
  }
  motion::SpliceOptions options;
  options.duration = duration + out.lead;
  AVATARA_TRY(spliced, motion::splice(library, requests, options));
  out.splice = std::move(spliced);
  return out;
}

}  // namespace avatara::player
