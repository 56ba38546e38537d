#include "runtime/core/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace avatara {

void JsonWriter::separate() {
  if (afterKey_) {
    afterKey_ = false;
    return;
  }
  if (levels_.empty()) return;
  if (!levels_.back().empty) out_ += ',';
  levels_.back().empty = false;
  if (compact_) return;
  out_ += '\n';
  out_.append(2 * levels_.size(), ' ');
}

JsonWriter& JsonWriter::beginObject() {
  separate();
  out_ += '{';
  levels_.push_back({false, true});
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  separate();
  out_ += '[';
  levels_.push_back({true, true});
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  close('}');
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  close(']');
  return *this;
}

void JsonWriter::close(char bracket) {
  const bool empty = levels_.back().empty;
  levels_.pop_back();
  if (!empty && !compact_) {
    out_ += '\n';
    out_.append(2 * levels_.size(), ' ');
  }
  out_ += bracket;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  separate();
  writeString(name);
  out_ += compact_ ? ":" : ": ";
  afterKey_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view text) {
  separate();
  writeString(text);
  return *this;
}

void JsonWriter::writeString(std::string_view text) {
  out_ += '"';
  for (unsigned char c : text) {
    switch (c) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\n': out_ += "\\n"; break;
      case '\r': out_ += "\\r"; break;
      case '\t': out_ += "\\t"; break;
      default:
        if (c < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
          out_ += escaped;
        } else {
          out_ += char(c);
        }
    }
  }
  out_ += '"';
}

// The shortest form that reads back as the number in its own type.
template <typename Real>
JsonWriter& JsonWriter::real(Real number) {
  if (!std::isfinite(number)) return null();
  separate();
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, number);
  out_.append(text, ec == std::errc() ? end : text);
  return *this;
}

JsonWriter& JsonWriter::value(double number) { return real(number); }
JsonWriter& JsonWriter::value(float number) { return real(number); }

JsonWriter& JsonWriter::value(long long number) {
  separate();
  out_ += std::to_string(number);
  return *this;
}

JsonWriter& JsonWriter::value(bool flag) {
  separate();
  out_ += flag ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::null() {
  separate();
  out_ += "null";
  return *this;
}

const std::string& JsonWriter::text() {
  if (out_.empty() || out_.back() != '\n') out_ += '\n';
  return out_;
}

}  // namespace avatara
