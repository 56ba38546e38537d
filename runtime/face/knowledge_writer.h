// Writes the expression and viseme knowledge bases (docs/face-knowledge.md), for the editor and
// any tool that changes one, the way the muscle layout writer does: exact numbers, and saved
// into the file's own text element by element, so that unchanged expressions and visemes keep
// their text and comments and an unchanged knowledge base leaves the file byte for byte as it was.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "runtime/face/face_knowledge.h"

namespace avatara::face {

std::string formatExpressions(const std::vector<Expression>& expressions);

// `original` (the text `before` was read from) changed to hold `after`.
std::string mergeExpressions(std::string_view original, const std::vector<Expression>& before,
                             const std::vector<Expression>& after);

// An expression's element: `<expression name=... base=... intensity=.../>` when it is still
// its base at that intensity, else its action units.
std::string formatExpression(const Expression& expression, const std::vector<Expression>& all, const std::string& indent);

// A viseme's element, its attributes, action units and channels on one line between its tags;
// a channel written for both sides (`x_left` and `x_right`, the same value) as one <pair>.
std::string formatViseme(const Viseme& viseme, const std::string& indent);
std::string formatVisemes(const std::vector<Viseme>& visemes);

// `original` (the text `before` was read from) with each changed viseme rewritten. The table's
// visemes are fixed (1..20): none is added or removed.
std::string mergeVisemes(std::string_view original, const std::vector<Viseme>& before, const std::vector<Viseme>& after);

}  // namespace avatara::face
