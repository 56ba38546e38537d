#include "runtime/pipeline/schedule.h"

#include <algorithm>
#include <cmath>

#include "runtime/pipeline/stages.h"

namespace avatara::pipeline {

namespace {

float smooth(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return float(x * x * (3.0 - 2.0 * x));
}

}  // namespace

float ScheduledExpression::weightAt(double t) const {
  if (t <= approach || t >= end) return 0.0f;
  if (t < peak) return intensity * smooth((t - approach) / std::max(peak - approach, 1e-6));
  if (t <= relax) return intensity;
  return intensity * (1.0f - smooth((t - relax) / std::max(end - relax, 1e-6)));
}

Result<Schedule> readSchedule(const pugi::xml_node& protocol) {
  if (std::string_view(protocol.name()) != "control-protocol") return Error{"not a <control-protocol>"};
  if (protocol.attribute("version").as_int() != kControlProtocolVersion)
    return Error{"control protocol version " + std::string(protocol.attribute("version").value()) + " is not supported"};
  Schedule s;
  s.duration = protocol.attribute("duration").as_double();
  s.audioOffset = protocol.attribute("audio-offset").as_double();
  for (pugi::xml_node n : protocol.children()) {
    const std::string_view kind = n.name();
    if (kind == "viseme")
      s.visemes.push_back({n.attribute("id").as_int(speech::kNeutralViseme), n.attribute("start").as_double(),
                           n.attribute("end").as_double(), n.attribute("phonemes").value()});
    else if (kind == "expression")
      s.expressions.push_back({n.attribute("name").value(), n.attribute("intensity").as_float(1.0f), n.attribute("approach").as_double(),
                               n.attribute("peak").as_double(), n.attribute("relax").as_double(), n.attribute("end").as_double()});
    else if (kind == "head")
      s.head.push_back({n.attribute("action").value(), n.attribute("start").as_double(), n.attribute("start").as_double(),
                        n.attribute("end").as_double()});
    else if (kind == "gesture")
      s.gestures.push_back({n.attribute("function").value(), n.attribute("start").as_double(), n.attribute("stroke").as_double(),
                            n.attribute("end").as_double(), n.attribute("intensity").as_float(1.0f)});
    else if (kind == "gaze")
      s.gaze.push_back({n.attribute("target").value(), n.attribute("start").as_double(), n.attribute("start").as_double(),
                        n.attribute("end").as_double()});
    else if (kind == "word")
      s.words.push_back({n.attribute("text").value(), n.attribute("start").as_double(), n.attribute("end").as_double()});
  }
  return s;
}

}  // namespace avatara::pipeline
