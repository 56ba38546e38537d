// The typed schedule of a performance: what the compile stage makes and the player evaluates at
// any time t — visemes, expressions with their approach, peak and relax times, head movements,
// gestures with their strokes, gaze, and the words. In one process it travels as this type; the
// XML control protocol (control_protocol.h) is its form between processes and on disk.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/speech/viseme_track.h"

namespace avatara::pipeline {

struct ScheduledExpression {
  std::string name;
  float intensity = 1.0f;
  double approach = 0, peak = 0, relax = 0, end = 0;
  // 0 before approach, easing to `intensity` at peak, holding to relax, easing to 0 at end.
  float weightAt(double t) const;
};

struct ScheduledMovement {
  std::string kind;  // head action (headShape), gesture function or gaze target (gazeDirectionOf)
  double start = 0, stroke = 0, end = 0;
  // Of a gesture, 0..1, choosing among units; of a head movement or gaze, a scale of its angles
  // (BML's amount; 1 the usual size).
  float intensity = 1.0f;
  int repetitions = 0;  // of a nod or shake: dips or turns (0: its usual two or three)
};

struct ScheduledWord {
  std::string text;
  double start = 0, end = 0;
};

struct Schedule {
  double duration = 0.0;
  double audioOffset = 0.0;
  // Whether the player may add blinks and the procedural life layer (eye movements, accents,
  // breathing, sway) under these commands: a script can switch them off (docs/script.md).
  bool blinks = true, life = true;
  std::vector<speech::VisemeSegment> visemes;
  std::vector<ScheduledExpression> expressions;
  std::vector<ScheduledMovement> head, gestures, gaze;
  std::vector<ScheduledWord> words;

  // Appends another schedule's commands with their times shifted by `offset` (the sentences of
  // a streamed script, each following the one before).
  void append(const Schedule& other, double offset);
};

// The shapes of the commands, decided here once for the compile stage (which times them on
// words) and the player (which evaluates them): an expression approaches 0.25 s before its first
// word and peaks 0.1 s into it, holds to the end of its last word and relaxes over 0.35 s; a
// head movement lasts 0.7 s from its word; a gesture prepares 0.6 s before its stroke and
// retracts by 0.8 s after it.
ScheduledExpression expressionOver(std::string name, float intensity, double firstWordStart, double lastWordEnd);
ScheduledMovement headMovementAt(std::string action, double wordStart);
ScheduledMovement gestureStrokingAt(std::string function, double stroke, float intensity);

// A head action as the player makes it: a held turn (radians about the body's axes — x to the
// avatar's left, y up, z forward: pitch tips the face down, yaw turns it to the avatar's left,
// roll tips the top of the head toward its right shoulder), or an oscillation of nods or shakes.
struct HeadShape {
  enum class Oscillation { None, Nod, Shake };
  Oscillation oscillation = Oscillation::None;
  float pitch = 0, yaw = 0, roll = 0;
};
// nod, shake, tilt-left/right, turn-left/right, up, down, up-left, up-right, down-left,
// down-right; nothing for another name.
std::optional<HeadShape> headShape(const std::string& action);

// Where the eyes turn for a named gaze target or direction (yaw to the avatar's left, pitch
// up, radians; the addressee is straight ahead); nothing for a name it does not know.
struct GazeDirection {
  float yaw = 0, pitch = 0;
};
std::optional<GazeDirection> gazeDirectionOf(const std::string& target);

// The phrases of the words: runs without a pause of `pause` seconds or more between them, as
// the first and last word of each (the blinks are drawn to their ends, the life layer looks
// away at their starts and accents their longest word).
inline constexpr double kPhrasePause = 0.25;
std::vector<std::pair<std::size_t, std::size_t>> phrases(const std::vector<ScheduledWord>& words, double pause = kPhrasePause);

}  // namespace avatara::pipeline
