// Writes the expression knowledge base (docs/face-knowledge.md), for the editor and any tool
// that changes one, the way the muscle layout writer does: exact numbers, and saved into the
// file's own text element by element, so that unchanged expressions keep their text and
// comments and an unchanged knowledge base leaves the file byte for byte as it was.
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

}  // namespace avatara::face
