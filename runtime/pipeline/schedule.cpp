#include "runtime/pipeline/schedule.h"

#include <algorithm>
#include <map>

#include "runtime/core/easing.h"

namespace avatara::pipeline {

float ScheduledExpression::weightAt(double t) const {
  if (t <= approach || t >= end) return 0.0f;
  if (t < peak) return intensity * float(smoothstep((t - approach) / std::max(peak - approach, 1e-6)));
  if (t <= relax) return intensity;
  return intensity * (1.0f - float(smoothstep((t - relax) / std::max(end - relax, 1e-6))));
}

void Schedule::append(const Schedule& other, double offset) {
  blinks = blinks && other.blinks;
  life = life && other.life;
  for (speech::VisemeSegment v : other.visemes) {
    v.start += offset, v.end += offset;
    visemes.push_back(std::move(v));
  }
  for (ScheduledExpression e : other.expressions) {
    e.approach += offset, e.peak += offset, e.relax += offset, e.end += offset;
    expressions.push_back(std::move(e));
  }
  auto shifted = [offset](std::vector<ScheduledMovement>& into, const std::vector<ScheduledMovement>& from) {
    for (ScheduledMovement m : from) {
      m.start += offset, m.stroke += offset, m.end += offset;
      into.push_back(std::move(m));
    }
  };
  shifted(head, other.head);
  shifted(gestures, other.gestures);
  shifted(gaze, other.gaze);
  for (ScheduledWord w : other.words) {
    w.start += offset, w.end += offset;
    words.push_back(std::move(w));
  }
  duration = std::max(duration, offset + other.duration);
}

ScheduledExpression expressionOver(std::string name, float intensity, double firstWordStart, double lastWordEnd) {
  const double peak = firstWordStart + 0.1, relax = std::max(peak, lastWordEnd);
  return {std::move(name), intensity, std::max(0.0, firstWordStart - 0.25), peak, relax, relax + 0.35};
}

ScheduledMovement headMovementAt(std::string action, double wordStart) {
  return {std::move(action), wordStart, wordStart, wordStart + 0.7, 1.0f};
}

ScheduledMovement gestureStrokingAt(std::string function, double stroke, float intensity) {
  return {std::move(function), std::max(0.0, stroke - 0.6), stroke, stroke + 0.8, intensity};
}

std::optional<HeadShape> headShape(const std::string& action) {
  using O = HeadShape::Oscillation;
  // The head joint turns by these and the neck by 0.4 of them: about 11, 21 and 11 degrees in all.
  constexpr float kTilt = 0.14f, kTurn = 0.26f, kUp = 0.14f;
  static const std::map<std::string, HeadShape> shapes = {
      {"nod", {O::Nod}},
      {"shake", {O::Shake}},
      {"tilt-left", {O::None, 0, 0, -kTilt}},
      {"tilt-right", {O::None, 0, 0, kTilt}},
      {"turn-left", {O::None, 0, kTurn, 0}},
      {"turn-right", {O::None, 0, -kTurn, 0}},
      {"up", {O::None, -kUp, 0, 0}},
      {"down", {O::None, kUp, 0, 0}},
      {"up-left", {O::None, -kUp, kTurn * 0.7f, 0}},
      {"up-right", {O::None, -kUp, -kTurn * 0.7f, 0}},
      {"down-left", {O::None, kUp, kTurn * 0.7f, 0}},
      {"down-right", {O::None, kUp, -kTurn * 0.7f, 0}},
  };
  auto it = shapes.find(action);
  if (it == shapes.end()) return std::nullopt;
  return it->second;
}

std::optional<GazeDirection> gazeDirectionOf(const std::string& target) {
  // Eyes turn up to about 30 degrees before the head would follow; these stay well inside.
  static const std::map<std::string, GazeDirection> targets = {
      {"addressee", {0.0f, 0.0f}},     {"listener", {0.0f, 0.0f}},      {"camera", {0.0f, 0.0f}},
      {"front", {0.0f, 0.0f}},         {"user", {0.0f, 0.0f}},          {"audience", {0.0f, 0.0f}},
      {"left", {0.35f, 0.0f}},         {"right", {-0.35f, 0.0f}},       {"up", {0.0f, 0.25f}},
      {"down", {0.0f, -0.3f}},         {"away", {-0.3f, 0.08f}},        {"aside", {-0.3f, 0.08f}},
      {"up-left", {0.3f, 0.2f}},       {"up-right", {-0.3f, 0.2f}},     {"down-left", {0.3f, -0.25f}},
      {"down-right", {-0.3f, -0.25f}}, {"thinking", {-0.25f, 0.22f}},
  };
  auto it = targets.find(target);
  if (it == targets.end()) return std::nullopt;
  return it->second;
}

std::vector<std::pair<std::size_t, std::size_t>> phrases(const std::vector<ScheduledWord>& words, double pause) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i == 0 || words[i].start - words[i - 1].end >= pause) out.push_back({i, i});
    else out.back().second = i;
  }
  return out;
}

}  // namespace avatara::pipeline
