// avatara read: how the avatar reads Chinese text aloud — its words and their pinyin — without
// speaking it; for checking a script's readings before a long render.
#include <fstream>

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include <iostream>
#include <sstream>

#include "apps/avatara/command_line.h"
#include "plugins/opencc/opencc_scripts.h"
#include "runtime/core/json_writer.h"
#include "runtime/core/utf8.h"
#include "runtime/speech/mandarin_reader.h"

namespace avatara::cli {

namespace {

const CommandHelp kHelp = {
    "avatara read --avatar FILE (--text \"...\" | --file FILE.txt) [--json]",
    "Reads Chinese text (simplified or traditional) as the avatar's Mandarin voice will: its\n"
    "words, each word's tone-numbered pinyin, and the characters it cannot read. A file is\n"
    "read line by line, one reading per line."};

const std::vector<FlagSpec> kFlags = {
    {"avatar", "FILE", "avatar description (its <reading language=\"zh\">)"},
    {"text", "TEXT", "the text to read"},
    {"file", "FILE", "a UTF-8 text file to read, line by line"},
    {"json", "", "the words and readings as JSON"},
};

}  // namespace

int runRead(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("read", args, kFlags, kHelp, flags)) return *exit;
  if (flags.has("text") == flags.has("file")) return usageError("read", "give exactly one of --text or --file");
  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("read", flags, avatar)) return *exit;
  const auto readings = avatar->readings();
  const auto files = readings.find("zh");
  if (files == readings.end()) return fail("read", *flags.get("avatar") + ": the avatar names no <reading language=\"zh\">");
  auto scripts = plugins::OpenccScripts::create();
  if (!scripts) std::cerr << "avatara read: warning: " << scripts.error().message << "\n";
  auto reader = speech::MandarinReader::load(files->second, scripts ? *scripts : nullptr);
  if (!reader) return fail("read", reader.error().message);

  std::vector<std::string> lines;
  std::string source = "<text>";
  if (auto text = flags.get("text")) {
    lines.push_back(*text);
  } else {
    source = *flags.get("file");
    auto read = readFileBounded(source, limits::kMaxTextBytes, "a text");
    if (!read) return fail("read", read.error().message);
    std::istringstream in(std::move(*read));
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
  }
  JsonWriter json;
  json.beginArray();
  std::size_t unread = 0;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const speech::MandarinReading reading = reader->read(lines[l]);
    for (const auto& c : reading.unread) {
      ++unread;
      std::cerr << "avatara read: warning: " << source << ":" << l + 1 << ":" << utf8::lineColumn(lines[l], c.offset).column
                << ": the Chinese character '" << c.character << "' has no reading; skipped\n";
    }
    if (!flags.has("json")) {
      std::cout << reading.pinyin() << "\n";
      continue;
    }
    json.beginObject().key("text").value(lines[l]).key("pinyin").value(reading.pinyin()).key("words").beginArray();
    for (const auto& t : reading.tokens) {
      if (t.kind != speech::ReadToken::Kind::Word && t.kind != speech::ReadToken::Kind::Number) continue;
      json.beginObject().key("text").value(t.text).key("pinyin").value(t.pinyin).endObject();
    }
    json.endArray().key("unread").beginArray();
    for (const auto& c : reading.unread) json.value(c.character);
    json.endArray().endObject();
  }
  json.endArray();
  if (flags.has("json")) std::cout << json.text();
  return kExitOk;
}

}  // namespace avatara::cli
