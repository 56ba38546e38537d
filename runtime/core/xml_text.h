// Writing XML that people also edit by hand. Numbers are written in the shortest form that
// reads back to the same float (so load → save → load keeps the model exactly), and a saved
// file is spliced into the text it came from, element by element, so that an animator's
// comments and layout survive every element the save did not change.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace avatara::xml_text {

// The shortest decimal d such that float(d) · scale == value: for a value stored in one unit
// and written in another (radians written as degrees, scale = π/180), and scale 1 for plain
// numbers. Never "-0".
std::string number(float value, float scale = 1.0f);
// The shortest decimal that reads back as `value` (0.7, not 0.69999999999999996).
std::string number(double value);
std::string vec3(const glm::vec3& v);

// `text` with &, <, > and " escaped for a double-quoted attribute value.
std::string escape(std::string_view text);

struct Span {
  std::size_t begin = 0, end = 0;  // [begin, end) of the text
  bool operator==(const Span&) const = default;
};

// The element whose '<' is at `open`: its start tag through its end tag (or "/>"), reading
// quoted attribute values, comments, CDATA and nested elements correctly. {open, open} when the
// text is not well formed there.
Span elementSpan(std::string_view text, std::size_t open);
// Its start tag alone, through '>'.
Span startTagSpan(std::string_view text, std::size_t open);
// The span widened to whole lines when only blanks share them: what to cut to remove it.
Span wholeLines(std::string_view text, Span span);
// The blanks before `open` on its line: the indentation of an element written there.
std::string indentAt(std::string_view text, std::size_t open);

// A replacement of a span of the text: what every writer that splices into a file's own text
// collects and applies at once.
struct Edit {
  Span span;
  std::string text;
};
// Applies non-overlapping edits; an insertion (an empty span) at the start of a replaced span
// goes before the replacement.
std::string applyEdits(std::string_view text, std::vector<Edit> edits);
// Rewriting the element whose '<' is at `open` as `format(indent)` (its text at that indent,
// ending with a newline): whole lines when it has its lines to itself, the element alone when
// it shares them.
Edit rewriteElement(std::string_view text, std::size_t open, const std::function<std::string(const std::string& indent)>& format);
// Cutting that element, with its lines when it has them to itself.
Edit removeElement(std::string_view text, std::size_t open);

// The start tag `tag` (its text) with attribute `name` set to `value` (escaped): the old value
// replaced where it stands, or the attribute added before the tag's end. Empty when the tag
// cannot be read.
std::string withAttribute(std::string_view tag, std::string_view name, std::string_view value);

}  // namespace avatara::xml_text
