// JSON for programs that read our results (`--json`, schedule exports), written without a JSON
// library: objects and arrays opened and closed in order, strings escaped, numbers in their
// shortest exact form, and non-finite numbers written as null (JSON has no NaN).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace avatara {

class JsonWriter {
 public:
  JsonWriter() = default;
  // Compact: no indentation, one line (a message on a socket, a line of a log).
  explicit JsonWriter(bool compact) : compact_(compact) {}

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  // Inside an object: the next value's name.
  JsonWriter& key(std::string_view name);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& value(double number);
  // A float in the shortest form that reads back as the float (0.5258, not 0.5257999897).
  JsonWriter& value(float number);
  JsonWriter& value(long long number);
  JsonWriter& value(int number) { return value((long long)number); }
  JsonWriter& value(std::size_t number) { return value((long long)number); }
  JsonWriter& value(bool flag);
  JsonWriter& null();

  // The document, indented by two spaces (unless compact), ending in a newline.
  const std::string& text();

 private:
  void separate();
  void close(char bracket);
  template <typename Real>
  JsonWriter& real(Real number);
  void writeString(std::string_view text);
  std::string out_;
  struct Level {
    bool array = false, empty = true;
  };
  std::vector<Level> levels_;
  bool afterKey_ = false;
  bool compact_ = false;
};

}  // namespace avatara
