// The XML control protocol read back (docs/control-protocol.md): what the player needs to
// evaluate any time t of a performance — visemes, expressions with their approach, peak and
// relax times, head movements, gestures with their strokes, and the words.
#pragma once

#include <string>
#include <vector>

#include <pugixml.hpp>

#include "runtime/core/result.h"
#include "runtime/speech/viseme_track.h"

namespace avatara::pipeline {

struct ScheduledExpression {
  std::string name;
  float intensity = 1.0f;
  double approach = 0, peak = 0, relax = 0, end = 0;
  // 0 before approach, easing to 1 at peak, holding to relax, easing to 0 at end.
  float weightAt(double t) const;
};

struct ScheduledMovement {
  std::string kind;  // head action ("nod", "shake"), gesture function or gaze target
  double start = 0, stroke = 0, end = 0;
  float intensity = 1.0f;  // of a gesture, 0..1
};

struct ScheduledWord {
  std::string text;
  double start = 0, end = 0;
};

struct Schedule {
  double duration = 0.0;
  double audioOffset = 0.0;
  std::vector<speech::VisemeSegment> visemes;
  std::vector<ScheduledExpression> expressions;
  std::vector<ScheduledMovement> head, gestures, gaze;
  std::vector<ScheduledWord> words;
};

Result<Schedule> readSchedule(const pugi::xml_node& protocol);

}  // namespace avatara::pipeline
