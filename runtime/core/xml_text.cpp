#include "runtime/core/xml_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace avatara::xml_text {

std::string number(double value) {
  if (value == 0.0) return "0";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("0");
}

std::string number(float value, float scale) {
  if (value == 0.0f) return "0";
  const double unscaled = double(value) / double(scale);
  char buffer[48];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, unscaled);
    float parsed = 0.0f;
    const std::string_view text(buffer);
    std::from_chars(text.data(), text.data() + text.size(), parsed);
    if (parsed * scale == value) return buffer;
  }
  // No decimal reads back exactly through the scale (rare); the nearest one.
  std::snprintf(buffer, sizeof buffer, "%.9g", unscaled);
  return buffer;
}

std::string vec3(const glm::vec3& v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// From a '<' that opens a tag: the index just past its '>', and whether it closed itself.
struct Tag {
  std::size_t end = std::string_view::npos;
  bool selfClosing = false;
  bool closing = false;
};

Tag readTag(std::string_view text, std::size_t open) {
  Tag tag;
  tag.closing = open + 1 < text.size() && text[open + 1] == '/';
  char quote = 0;
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      tag.end = i + 1;
      tag.selfClosing = text[i - 1] == '/';
      return tag;
    }
  }
  return tag;
}

}  // namespace

Span startTagSpan(std::string_view text, std::size_t open) {
  if (open >= text.size() || text[open] != '<') return {open, open};
  const Tag tag = readTag(text, open);
  if (tag.end == std::string_view::npos) return {open, open};
  return {open, tag.end};
}

Span elementSpan(std::string_view text, std::size_t open) {
  const Span start = startTagSpan(text, open);
  if (start.end == start.begin) return start;
  if (readTag(text, open).selfClosing) return start;
  int depth = 1;
  std::size_t i = start.end;
  while (i < text.size()) {
    const std::size_t lt = text.find('<', i);
    if (lt == std::string_view::npos) break;
    if (text.compare(lt, 4, "<!--") == 0) {
      const std::size_t close = text.find("-->", lt + 4);
      if (close == std::string_view::npos) break;
      i = close + 3;
      continue;
    }
    if (text.compare(lt, 9, "<![CDATA[") == 0) {
      const std::size_t close = text.find("]]>", lt + 9);
      if (close == std::string_view::npos) break;
      i = close + 3;
      continue;
    }
    if (text.compare(lt, 2, "<?") == 0) {
      const std::size_t close = text.find("?>", lt + 2);
      if (close == std::string_view::npos) break;
      i = close + 2;
      continue;
    }
    const Tag tag = readTag(text, lt);
    if (tag.end == std::string_view::npos) break;
    if (tag.closing) {
      if (--depth == 0) return {open, tag.end};
    } else if (!tag.selfClosing) {
      ++depth;
    }
    i = tag.end;
  }
  return {open, open};
}

Span wholeLines(std::string_view text, Span span) {
  std::size_t begin = span.begin;
  while (begin > 0 && (text[begin - 1] == ' ' || text[begin - 1] == '\t')) --begin;
  std::size_t end = span.end;
  while (end < text.size() && (text[end] == ' ' || text[end] == '\t' || text[end] == '\r')) ++end;
  const bool lineStart = begin == 0 || text[begin - 1] == '\n';
  const bool lineEnd = end == text.size() || text[end] == '\n';
  if (!lineStart || !lineEnd) return span;
  if (end < text.size()) ++end;  // the newline
  return {begin, end};
}

std::string indentAt(std::string_view text, std::size_t open) {
  std::size_t begin = open;
  while (begin > 0 && (text[begin - 1] == ' ' || text[begin - 1] == '\t')) --begin;
  if (begin > 0 && text[begin - 1] != '\n') return "  ";
  return std::string(text.substr(begin, open - begin));
}

std::string applyEdits(std::string_view text, std::vector<Edit> edits) {
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
    return a.span.begin != b.span.begin ? a.span.begin > b.span.begin : a.span.end > b.span.end;
  });
  std::string out(text);
  for (const Edit& e : edits) out.replace(e.span.begin, e.span.end - e.span.begin, e.text);
  return out;
}

Edit rewriteElement(std::string_view text, std::size_t open, const std::function<std::string(const std::string&)>& format) {
  const Span span = elementSpan(text, open);
  const Span lines = wholeLines(text, span);
  const std::string indent = indentAt(text, open);
  std::string formatted = format(indent);
  if (!(lines == span)) return {lines, std::move(formatted)};
  return {span, formatted.substr(indent.size(), formatted.size() - indent.size() - 1)};
}

Edit removeElement(std::string_view text, std::size_t open) { return {wholeLines(text, elementSpan(text, open)), ""}; }

std::string withAttribute(std::string_view tag, std::string_view name, std::string_view value) {
  const std::string escaped = escape(value);
  // Find ` name=` outside quoted values.
  char quote = 0;
  for (std::size_t i = 1; i + name.size() + 1 < tag.size(); ++i) {
    const char c = tag[i];
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
      continue;
    }
    const bool boundary = tag[i - 1] == ' ' || tag[i - 1] == '\t' || tag[i - 1] == '\n' || tag[i - 1] == '\r';
    if (!boundary || tag.compare(i, name.size(), name) != 0) continue;
    std::size_t j = i + name.size();
    while (j < tag.size() && (tag[j] == ' ' || tag[j] == '\t')) ++j;
    if (j >= tag.size() || tag[j] != '=') continue;
    ++j;
    while (j < tag.size() && (tag[j] == ' ' || tag[j] == '\t')) ++j;
    if (j >= tag.size() || (tag[j] != '"' && tag[j] != '\'')) return {};
    const char q = tag[j];
    const std::size_t close = tag.find(q, j + 1);
    if (close == std::string_view::npos) return {};
    return std::string(tag.substr(0, j + 1)) + escaped + std::string(tag.substr(close));
  }
  const std::size_t end = tag.size() >= 2 && tag.compare(tag.size() - 2, 2, "/>") == 0 ? tag.size() - 2 : tag.size() - 1;
  if (tag.empty() || tag.back() != '>') return {};
  return std::string(tag.substr(0, end)) + " " + std::string(name) + "=\"" + escaped + "\"" + std::string(tag.substr(end));
}

}  // namespace avatara::xml_text
