// What the avatar does when it is not speaking, as schedules the runtime's player performs like
// any other (its blinks, breathing, sway and small eye movements come from the life layer):
//   listening  while the visitor types or speaks: eyes on the visitor, attentive brows, a small
//              nod every few seconds
//   thinking   between a question and the first word of the answer: a glance up and aside
//   idle       between turns: nothing commanded, so only the life layer — never frozen
#pragma once

#include <map>
#include <string>

#include "runtime/pipeline/schedule.h"

namespace avatara::livehelp {

// By name: "listening", "thinking", "idle".
std::map<std::string, pipeline::Schedule> behaviourSchedules();

}  // namespace avatara::livehelp
