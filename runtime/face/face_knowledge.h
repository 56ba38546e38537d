// The face's knowledge bases (XML, docs/face-knowledge.md): FACS action units as muscle
// contractions and rotator angles, named expressions as action-unit intensities, and the
// paper's 20 visemes (Table 1) as poses. Everything a face shows is a blend of these.
#pragma once

#include <algorithm>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/face/face_rig.h"

namespace avatara::face {

// A channel's value at full intensity: a contraction (0..1), or for a rotator an angle in
// degrees. `line` remembers where it was written, for errors found when binding to a rig.
struct ChannelValue {
  std::string channel;
  float value = 0.0f;
  int line = 0;

  // The same setting, wherever it was written.
  bool sameAs(const ChannelValue& other) const { return channel == other.channel && value == other.value; }
};

struct ActionUnit {
  int id = 0;
  std::string name;
  std::vector<ChannelValue> channels;
};

using ActionUnitWeights = std::map<int, float>;  // AU id → intensity

struct Expression {
  std::string name;
  std::string description;
  ActionUnitWeights actionUnits;  // resolved: a based expression holds its base's, scaled
  std::string base;               // written as another expression at an intensity, or empty
  float baseIntensity = 1.0f;
  int line = 0;

  // The same expression, wherever it was written.
  bool sameAs(const Expression& other) const {
    return name == other.name && description == other.description && actionUnits == other.actionUnits &&
           base == other.base && baseIntensity == other.baseIntensity;
  }
};

struct Viseme {
  int id = 0;           // 1..20 as in the paper's Table 1
  std::string name;
  std::string mandarin;  // the Mandarin initials/finals it shows
  std::string english;   // the English phonemes
  std::string oculus;    // the Oculus/Meta viseme name, for export
  ActionUnitWeights actionUnits;
  std::vector<ChannelValue> channels;
  int line = 0;

  // The same viseme, wherever it was written.
  bool sameAs(const Viseme& other) const {
    return id == other.id && name == other.name && mandarin == other.mandarin && english == other.english &&
           oculus == other.oculus && actionUnits == other.actionUnits &&
           std::equal(channels.begin(), channels.end(), other.channels.begin(), other.channels.end(),
                      [](const ChannelValue& a, const ChannelValue& b) { return a.sameAs(b); });
  }
};

struct FaceKnowledge {
  std::filesystem::path actionUnitFile, expressionFile, visemeFile;
  std::vector<ActionUnit> actionUnits;
  std::vector<Expression> expressions;
  std::vector<Viseme> visemes;

  const ActionUnit* findActionUnit(int id) const;
  const Expression* findExpression(const std::string& name) const;
  const Viseme* findViseme(int id) const;
};

Result<FaceKnowledge> loadFaceKnowledge(const std::filesystem::path& actionUnits,
                                        const std::filesystem::path& expressions,
                                        const std::filesystem::path& visemes);

// Every channel named must exist in the rig, and every action unit an expression or viseme
// uses must be defined; errors name the file and line. (BoundKnowledge::bind does this while
// compiling the tables; this is for a check alone.)
Status checkAgainst(const FaceKnowledge& knowledge, const FaceRig& rig);

}  // namespace avatara::face
