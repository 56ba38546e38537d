#include "apps/live-help/behaviour_clips.h"

namespace avatara::livehelp {

namespace {

pipeline::ScheduledMovement movement(std::string kind, double start, double end, float intensity, int repetitions = 0) {
  pipeline::ScheduledMovement m;
  m.kind = std::move(kind);
  m.start = start;
  m.stroke = start + 0.3 * (end - start);
  m.end = end;
  m.intensity = intensity;
  m.repetitions = repetitions;
  return m;
}

pipeline::ScheduledExpression held(std::string name, float intensity, double from, double to, double ease) {
  return {std::move(name), intensity, from, from + ease, to - ease, to};
}

}  // namespace

std::map<std::string, pipeline::Schedule> behaviourSchedules() {
  std::map<std::string, pipeline::Schedule> clips;

  // Six seconds the page loops: one small nod near the start and one past the middle (a listener
  // nods every few seconds, Duncan's back-channel), brows a little raised throughout.
  pipeline::Schedule& listening = clips["listening"];
  listening.duration = 6.0;
  listening.expressions.push_back(held("interest", 0.45f, 0.0, 6.0, 0.4));
  listening.head.push_back(movement("nod", 1.2, 1.9, 0.35f, 1));
  listening.head.push_back(movement("nod", 4.1, 4.8, 0.3f, 1));
  listening.gaze.push_back(movement("addressee", 0.0, 6.0, 1.0f));

  // A glance up and aside while the answer is found, with the brows drawn a little.
  pipeline::Schedule& thinking = clips["thinking"];
  thinking.duration = 1.6;
  thinking.gaze.push_back(movement("thinking", 0.1, 1.4, 0.8f));
  thinking.expressions.push_back(held("thinking", 0.35f, 0.0, 1.6, 0.3));
  thinking.head.push_back(movement("up-right", 0.1, 1.5, 0.3f));

  // Nothing commanded but one glance aside: the life layer blinks, breathes, sways and moves
  // the eyes by itself.
  pipeline::Schedule& idle = clips["idle"];
  idle.duration = 10.0;
  idle.gaze.push_back(movement("aside", 6.2, 7.1, 0.5f));
  return clips;
}

}  // namespace avatara::livehelp
