#include "runtime/core/xml_file.h"

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/core/number.h"
#include "runtime/core/text.h"
#include "runtime/core/utf8.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

namespace avatara {

namespace {

// A whole finite float, spaces around it allowed, and no larger than any quantity in an
// authored file can honestly be (a million metres, degrees or seconds): beyond, squares and
// sums of it overflow floats downstream.
std::optional<float> parseFloat(std::string_view s) {
  auto value = toNumber<float>(trimmed(s));
  if (value && std::fabs(*value) > limits::kMaxAuthoredMagnitude) return std::nullopt;
  return value;
}

std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == ',')) ++i;
    std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != ',') ++i;
    if (i > start) words.push_back(s.substr(start, i - start));
  }
  return words;
}

}  // namespace

std::string describe(const pugi::xml_node& node) {
  std::string s = "<";
  s += node.name();
  if (auto id = node.attribute("id")) s += std::string(" id=\"") + id.value() + "\"";
  else if (auto name = node.attribute("name")) s += std::string(" name=\"") + name.value() + "\"";
  return s + ">";
}

const std::size_t XmlFile::kDefaultMaxBytes = limits::kMaxDescriptionBytes;

Result<XmlFile> XmlFile::load(const std::filesystem::path& path, std::size_t maxBytes) {
  AVATARA_TRY(text, readFileBounded(path, maxBytes, "an XML file"));
  return parse(std::move(text), path);
}

namespace {

// The first element nested deeper than the limit, found without recursion (the readers after
// this one recurse, and may, because nothing deeper gets to them).
pugi::xml_node tooDeep(const pugi::xml_node& root) {
  pugi::xml_node node = root;
  int depth = 1;
  while (node) {
    if (depth > limits::kMaxXmlDepth) return node;
    if (pugi::xml_node child = node.first_child()) {
      node = child;
      ++depth;
      continue;
    }
    while (node && !node.next_sibling() && node != root) {
      node = node.parent();
      --depth;
    }
    if (!node || node == root) break;
    node = node.next_sibling();
  }
  return {};
}

}  // namespace

Result<XmlFile> XmlFile::parse(std::string text, const std::filesystem::path& nameForErrors) {
  XmlFile file;
  file.path_ = nameForErrors;
  file.lineStarts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') file.lineStarts_.push_back(i + 1);

  file.source_ = std::make_shared<const std::string>(text);
  file.document_ = std::make_shared<pugi::xml_document>();
  const pugi::xml_parse_result parsed =
      file.document_->load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_ws_pcdata_single);
  if (!parsed) {
    const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(parsed.offset, 0));
    const auto line = std::upper_bound(file.lineStarts_.begin(), file.lineStarts_.end(), offset) -
                      file.lineStarts_.begin();
    // file:line:column, as compilers write it.
    const std::size_t column = offset - file.lineStarts_[std::size_t(line - 1)] + 1;
    return errorAt(nameForErrors.string(), static_cast<int>(line),
                   std::to_string(column) + ": malformed XML: " + parsed.description());
  }
  if (!file.document_->document_element())
    return errorAt(nameForErrors.string(), "no root element");
  if (const pugi::xml_node deep = tooDeep(file.document_->document_element()))
    return errorAt(nameForErrors.string(), file.lineOf(deep),
                   describe(deep) + ": elements nest deeper than " + std::to_string(limits::kMaxXmlDepth) +
                       " levels (docs/limits.md)");
  return file;
}

int XmlFile::lineOf(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return 0;
  return static_cast<int>(std::upper_bound(lineStarts_.begin(), lineStarts_.end(),
                                           static_cast<std::size_t>(offset)) - lineStarts_.begin());
}

int XmlFile::columnOf(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  const int line = lineOf(node);
  if (offset < 0 || line < 1) return 0;
  // The offset points at the element's name; its '<' is one column before.
  return static_cast<int>(std::size_t(offset) - lineStarts_[std::size_t(line - 1)]);
}

std::string XmlFile::positionIn(const pugi::xml_node& text, std::size_t offset) const {
  const std::ptrdiff_t start = text.offset_debug();
  if (start < 0 || !source_) return std::to_string(lineOf(text)) + ":" + std::to_string(columnOf(text));
  const utf8::LineColumn at = utf8::lineColumn(*source_, std::size_t(start) + offset);
  return std::to_string(at.line) + ":" + std::to_string(at.column);
}

Error XmlFile::error(const pugi::xml_node& node, const std::string& what) const {
  return errorAt(path_.string(), lineOf(node), describe(node) + ": " + what);
}

Status XmlFile::allowAttributes(const pugi::xml_node& node,
                                std::initializer_list<std::string_view> names) const {
  for (const pugi::xml_attribute& a : node.attributes()) {
    if (std::find(names.begin(), names.end(), std::string_view(a.name())) != names.end()) continue;
    std::string expected;
    for (auto n : names) expected += (expected.empty() ? "" : ", ") + std::string(n);
    return error(node, std::string("unknown attribute '") + a.name() + "' (expected " +
                           (expected.empty() ? "none" : expected) + ")");
  }
  return success();
}

Status XmlFile::allowChildren(const pugi::xml_node& node,
                              std::initializer_list<std::string_view> names) const {
  for (const pugi::xml_node& child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    if (std::find(names.begin(), names.end(), std::string_view(child.name())) != names.end()) continue;
    std::string expected;
    for (auto n : names) expected += (expected.empty() ? "<" : ">, <") + std::string(n);
    if (!expected.empty()) expected += ">";
    return errorAt(path_.string(), lineOf(child),
                   std::string("unknown element <") + child.name() + "> inside " + describe(node) +
                       " (expected " + (expected.empty() ? "no elements" : expected) + ")");
  }
  return success();
}

Result<std::string> XmlFile::text(const pugi::xml_node& node, const char* attribute) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) return error(node, std::string("missing attribute '") + attribute + "'");
  if (!*a.value()) return error(node, std::string("attribute '") + attribute + "' is empty");
  return std::string(a.value());
}

std::string XmlFile::text(const pugi::xml_node& node, const char* attribute,
                          const std::string& fallback) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  return a ? std::string(a.value()) : fallback;
}

Result<float> XmlFile::number(const pugi::xml_node& node, const char* attribute,
                              std::optional<float> fallback) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) {
    if (fallback) return *fallback;
    return error(node, std::string("missing attribute '") + attribute + "' (a number)");
  }
  if (auto value = parseFloat(a.value())) return *value;
  return error(node, std::string("attribute '") + attribute + "' must be a finite number up to 1e6 in size, got '" +
                         a.value() + "'");
}

Result<float> XmlFile::number(const pugi::xml_node& node, const char* attribute, double lo, double hi,
                              std::optional<float> fallback) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) return number(node, attribute, fallback);
  auto value = number(node, attribute, fallback);
  if (value && *value >= lo && *value <= hi) return value;
  std::ostringstream range;
  range << lo << ".." << hi;
  return error(node, std::string("attribute '") + attribute + "' must be a number in " + range.str() + ", got '" + a.value() + "'");
}

Result<glm::vec3> XmlFile::vec3(const pugi::xml_node& node, const char* attribute,
                                std::optional<glm::vec3> fallback) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) {
    if (fallback) return *fallback;
    return error(node, std::string("missing attribute '") + attribute + "' (three numbers)");
  }
  const auto words = splitWords(a.value());
  glm::vec3 v(0.0f);
  bool good = words.size() == 3;
  for (std::size_t i = 0; good && i < 3; ++i) {
    auto value = parseFloat(words[i]);
    good = value.has_value();
    if (good) v[static_cast<int>(i)] = *value;
  }
  if (!good)
    return error(node, std::string("attribute '") + attribute + "' must be three finite numbers up to 1e6 in size, got '" +
                           a.value() + "'");
  return v;
}

Result<std::vector<std::uint32_t>> XmlFile::indices(const pugi::xml_node& node) const {
  std::vector<std::uint32_t> out;
  for (std::string_view word : splitWords(node.text().get())) {
    std::uint32_t value = 0;
    if (!parseNumber(word, value))
      return error(node, "expected vertex indices (non-negative integers), got '" + std::string(word) + "'");
    out.push_back(value);
  }
  return out;
}

}  // namespace avatara
