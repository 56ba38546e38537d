// What BML's lexemes become on this avatar: the core head, face and gesture lexemes of BML 1.0
// and the forms other realizers write (Greta's "Up_Left", pre-1.0's type="NOD"), mapped onto
// the head actions the player makes, the expressions and FACS action units of the face
// knowledge, and the motion database's communicative functions. Whatever is not realised, or
// realised only in part, comes back with the reason, for the parse stage to warn with.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace avatara::pipeline::bml {

struct Realisation {
  std::string name;  // what the avatar does; empty: nothing
  std::string note;  // what is lost on the way, to warn about (empty: nothing)
  float scale = 1.0f;  // of the movement's size, where the lexeme names one ("Nod_Big")
};

// → nod, shake, tilt-left, tilt-right, turn-left, turn-right, up, down, up-left, up-right,
// down-left, down-right (the player's head actions).
Realisation headLexeme(std::string_view lexeme);
// → an expression the face knows (`expressions`; any name when the list is empty), or action
// units written "au1+au2" (BML's RAISE_BROWS and the like).
Realisation faceLexeme(std::string_view lexeme, const std::vector<std::string>& expressions);
// → one of the motion database's functions (`functions`; unchecked when empty).
Realisation gestureLexeme(std::string_view lexeme, const std::vector<std::string>& functions);
// BML's offsetDirection (RIGHT, UPLEFT, POLAR...) → the player's gaze directions.
Realisation gazeDirection(std::string_view direction);
// The gaze targets the player knows ("addressee", "camera", "left"...), lowercased.
bool knownGazeTarget(std::string_view target);

// The head actions the player makes, for scripts' <head action> and its messages.
const std::vector<std::string>& headActions();

}  // namespace avatara::pipeline::bml
