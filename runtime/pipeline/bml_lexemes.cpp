#include "runtime/pipeline/bml_lexemes.h"

#include <algorithm>
#include <map>

#include "runtime/core/text.h"
#include "runtime/pipeline/schedule.h"

namespace avatara::pipeline::bml {

namespace {

// "Up_Left", "TILT-LEFT", "tilt left" → "up_left", "tilt_left", "tilt_left".
std::string normalised(std::string_view lexeme) {
  std::string out;
  for (char c : lexeme) {
    if (c == '-' || c == ' ' || c == '.') c = '_';
    out += char(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return names.empty() || std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

const std::vector<std::string>& headActions() {
  static const std::vector<std::string> actions = {"nod", "shake", "tilt-left", "tilt-right", "turn-left", "turn-right",
                                                   "up", "down", "up-left", "up-right", "down-left", "down-right"};
  return actions;
}

Realisation headLexeme(std::string_view lexeme) {
  std::string l = normalised(lexeme);
  // Greta writes directions with "aside" for a turn ("Down_Aside_Right", "Aside_Left").
  for (std::string_view filler : {"aside_", "_aside"})
    for (std::size_t at; (at = l.find(filler)) != std::string::npos;) l.erase(at, filler.size());
  static const std::map<std::string, std::string> direct = {
      {"nod", "nod"},           {"shake", "shake"},           {"tilt_left", "tilt-left"},   {"tilt_right", "tilt-right"},
      {"turn_left", "turn-left"}, {"turn_right", "turn-right"}, {"left", "turn-left"},       {"right", "turn-right"},
      {"up", "up"},             {"down", "down"},             {"up_left", "up-left"},       {"up_right", "up-right"},
      {"down_left", "down-left"}, {"down_right", "down-right"}, {"left_up", "up-left"},     {"right_up", "up-right"},
      {"left_down", "down-left"}, {"right_down", "down-right"}, {"raise", "up"},            {"lower", "down"},
      {"nod_up", "up"},         {"nod_down", "nod"},          {"tilt_down", "down"},        {"tilt_up", "up"}};
  if (auto it = direct.find(l); it != direct.end()) return {it->second, {}};
  // Greta's sized nods and shakes: "Nod_Middle", "Shake_Big", "NOD_small".
  for (const char* base : {"nod", "shake"}) {
    const std::string prefix = std::string(base) + "_";
    if (l.rfind(prefix, 0) != 0) continue;
    const std::string size = l.substr(prefix.size());
    if (size == "small" || size == "little") return {base, {}, 0.6f};
    if (size == "middle" || size == "medium" || size == "normal") return {base, {}, 1.0f};
    if (size == "big" || size == "large") return {base, {}, 1.5f};
  }
  if (l == "tilt") return {"tilt-right", "head lexeme '" + std::string(lexeme) + "' names no side; the head tilts to the right"};
  if (l == "turn") return {"turn-right", "head lexeme '" + std::string(lexeme) + "' names no side; the head turns to the right"};
  return {{}, "head lexeme '" + std::string(lexeme) + "' is not one the avatar makes (" + join(headActions(), ", ") + ")"};
}

Realisation faceLexeme(std::string_view lexeme, const std::vector<std::string>& expressions) {
  const std::string l = normalised(lexeme);
  // BML 1.0's face lexemes, as FACS action units.
  struct Units {
    const char* units;
    const char* side;  // the one side BML names, which the face moves on both
  };
  static const std::map<std::string, Units> core = {
      {"oblique_brows", {"au1+au4", nullptr}},     {"raise_brows", {"au1+au2", nullptr}},
      {"raise_left_brow", {"au1+au2", "left"}},    {"raise_right_brow", {"au1+au2", "right"}},
      {"lower_brows", {"au4", nullptr}},           {"lower_left_brow", {"au4", "left"}},
      {"lower_right_brow", {"au4", "right"}},      {"lower_mouth_corners", {"au15", nullptr}},
      {"lower_left_mouth_corner", {"au15", "left"}}, {"lower_right_mouth_corner", {"au15", "right"}},
      {"raise_mouth_corners", {"au12", nullptr}},  {"raise_left_mouth_corner", {"au12", "left"}},
      {"raise_right_mouth_corner", {"au12", "right"}}, {"open_mouth", {"au25+au26", nullptr}},
      {"open_lips", {"au25", nullptr}},            {"widen_eyes", {"au5", nullptr}},
      {"close_eyes", {"au43", nullptr}},           {"blink", {"au45", nullptr}},
      {"wrinkle_nose", {"au9", nullptr}},          {"press_lips", {"au24", nullptr}},
      {"pucker_lips", {"au18", nullptr}},          {"squint", {"au7", nullptr}},
      // Greta's names for the same.
      {"eyebrows_raise", {"au1+au2", nullptr}},    {"eyebrows_frown", {"au4", nullptr}},
      {"eyebrows_up", {"au1+au2", nullptr}},       {"eyebrows_down", {"au4", nullptr}}};
  if (auto it = core.find(l); it != core.end()) {
    if (!it->second.side) return {it->second.units, {}};
    return {it->second.units, "face lexeme '" + std::string(lexeme) + "' moves one side; this face moves both (" +
                                  it->second.side + " alone is not realised)"};
  }
  // Anything else is an expression of the face knowledge ("joy", Greta's "smile"), or of its
  // family ("Smile_Small_Open" → smile_open, else smile).
  if (contains(expressions, l)) return {l, {}};
  for (std::size_t cut = l.rfind('_'); cut != std::string::npos && cut > 0; cut = l.rfind('_', cut - 1)) {
    const std::string family = l.substr(0, cut);
    const std::string last = family.substr(0, family.find('_')) + l.substr(l.rfind('_'));
    for (const std::string& candidate : {last, family, family.substr(0, family.find('_'))})
      if (!expressions.empty() && contains(expressions, candidate))
        return {candidate, "face lexeme '" + std::string(lexeme) + "' is shown as the expression '" + candidate + "'"};
  }
  return {{}, "face lexeme '" + std::string(lexeme) + "' is neither a BML 1.0 face lexeme nor an expression this face knows"};
}

Realisation gestureLexeme(std::string_view lexeme, const std::vector<std::string>& functions) {
  std::string l = normalised(lexeme);
  std::string dashed = l;
  std::replace(dashed.begin(), dashed.end(), '_', '-');
  if (!functions.empty() && contains(functions, dashed)) return {dashed, {}};
  static const std::map<std::string, std::string> common = {
      {"beat", "emphasis-beat"},       {"beat_both", "emphasis-beat"},   {"beat_left", "emphasis-beat"},
      {"beat_right", "emphasis-beat"}, {"emphasis", "emphasis-beat"},    {"baton", "emphasis-beat"},
      {"point", "point-addressee"},    {"pointing", "point-addressee"},  {"deictic", "point-addressee"},
      {"you", "point-addressee"},      {"point_you", "point-addressee"}, {"self", "point-self"},
      {"me", "point-self"},            {"point_self", "point-self"},     {"wave", "greeting"},
      {"hello", "greeting"},           {"greet", "greeting"},            {"bye", "farewell"},
      {"goodbye", "farewell"},         {"offer", "offer"},               {"palm_up", "offer"},
      {"open_palm", "offer"},          {"palms_up", "offer"},            {"shrug", "uncertainty-shrug"},
      {"stop", "stop"},                {"halt", "stop"},                 {"think", "thinking"},
      {"chin", "thinking"},            {"count", "enumeration"},         {"enumerate", "enumeration"},
      {"no", "negation"},              {"sweep", "negation"},            {"negate", "negation"},
      {"welcome", "welcome"},          {"open_arms", "welcome"},         {"agree", "agreement"},
      {"yes", "agreement"},            {"wag", "reprimand"},             {"finger_wag", "reprimand"},
      // Greta's gesture families (ask_Ges_B, inform_Ges_B_Spread...): the palm-up open hand of
      // asking, informing and suggesting; refusal's sweep; the index's point.
      {"ask", "offer"},                {"inform", "offer"},              {"suggest", "offer"},
      {"refuse", "negation"},          {"index", "point-addressee"},     {"allright", "agreement"}};
  if (auto it = common.find(l); it != common.end() && contains(functions, it->second)) return {it->second, {}};
  // A lexeme of a family ("Beat_Pos_B_Social", "Deictic_Self"): the family's function, which
  // makes a gesture of that kind though not the form named.
  if (const std::size_t cut = l.find('_'); cut != std::string::npos) {
    const std::string family = l.substr(0, cut);
    std::string function;
    if (l.find("self") != std::string::npos && (family == "deictic" || family == "point" || family == "pointing")) function = "point-self";
    else if (auto it = common.find(family); it != common.end()) function = it->second;
    if (!function.empty() && contains(functions, function))
      return {function, "gesture lexeme '" + std::string(lexeme) + "' is made as its family's function '" + function +
                            "'; the form it names is not in the motion database"};
  }
  // Unchecked (no database to ask): the name as a function.
  if (functions.empty()) return {dashed, {}};
  return {{}, "gesture lexeme '" + std::string(lexeme) + "' matches no communicative function of the motion database"};
}

Realisation gazeDirection(std::string_view direction) {
  const std::string l = normalised(direction);
  static const std::map<std::string, std::string> directions = {
      {"right", "right"},         {"left", "left"},           {"up", "up"},           {"down", "down"},
      {"upright", "up-right"},    {"upleft", "up-left"},      {"downright", "down-right"}, {"downleft", "down-left"},
      {"up_right", "up-right"},   {"up_left", "up-left"},     {"down_right", "down-right"}, {"down_left", "down-left"}};
  if (auto it = directions.find(l); it != directions.end()) return {it->second, {}};
  return {{}, "gaze offsetDirection '" + std::string(direction) + "' is not realised (POLAR angles and others)"};
}

bool knownGazeTarget(std::string_view target) {
  std::string name = normalised(target);
  std::replace(name.begin(), name.end(), '_', '-');
  return gazeDirectionOf(name).has_value();
}

}  // namespace avatara::pipeline::bml
