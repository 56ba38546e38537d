// Every file users author is XML (avatar descriptions, muscle layouts, knowledge bases,
// scripts). XmlFile wraps a parsed document with what error messages need: the line of every
// element, and typed attribute readers that fail with "file:line: <element> attribute 'x' ...".
#pragma once

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <pugixml.hpp>

#include "runtime/core/result.h"

namespace avatara {

class XmlFile {
 public:
  // Reads and parses; a missing file, one larger than `maxBytes`, malformed XML or elements
  // nested deeper than limits::kMaxXmlDepth are errors naming the file and line.
  static Result<XmlFile> load(const std::filesystem::path& path, std::size_t maxBytes = kDefaultMaxBytes);
  static Result<XmlFile> parse(std::string text, const std::filesystem::path& nameForErrors);
  static const std::size_t kDefaultMaxBytes;

  const std::filesystem::path& path() const { return path_; }
  pugi::xml_node root() const { return document_->document_element(); }

  int lineOf(const pugi::xml_node& node) const;
  int columnOf(const pugi::xml_node& node) const;
  // "line:column" of the byte `offset` into a text node's value, the column counted in
  // characters as editors count them (a text with entity references or CR LF line ends is
  // shifted by the bytes they saved).
  std::string positionIn(const pugi::xml_node& text, std::size_t offset) const;
  Error error(const pugi::xml_node& node, const std::string& what) const;

  // Unknown attributes or child elements are errors: a misspelt name silently ignored is the
  // worst kind of bug in an authored file.
  Status allowAttributes(const pugi::xml_node& node, std::initializer_list<std::string_view> names) const;
  Status allowChildren(const pugi::xml_node& node, std::initializer_list<std::string_view> names) const;

  Result<std::string> text(const pugi::xml_node& node, const char* attribute) const;  // required
  std::string text(const pugi::xml_node& node, const char* attribute, const std::string& fallback) const;
  Result<float> number(const pugi::xml_node& node, const char* attribute,
                       std::optional<float> fallback = std::nullopt) const;
  // Also within [lo, hi]: "attribute 'elasticity' must be a number in 0..10, got '3e38'".
  Result<float> number(const pugi::xml_node& node, const char* attribute, double lo, double hi,
                       std::optional<float> fallback = std::nullopt) const;
  Result<glm::vec3> vec3(const pugi::xml_node& node, const char* attribute,
                         std::optional<glm::vec3> fallback = std::nullopt) const;
  Result<std::vector<std::uint32_t>> indices(const pugi::xml_node& node) const;  // element text

 private:
  XmlFile() = default;
  std::filesystem::path path_;
  std::shared_ptr<pugi::xml_document> document_;
  std::vector<std::size_t> lineStarts_;
  std::shared_ptr<const std::string> source_;
};

// "<name>" or "<name id="x">" for messages.
std::string describe(const pugi::xml_node& node);

}  // namespace avatara
