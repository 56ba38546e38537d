// avatara unpack: an .avatara package's files written back out as an editable folder.
#include <iostream>

#include "apps/avatara/command_line.h"
#include "package/package.h"
#include "runtime/core/json_writer.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {
    {"out", "FOLDER", "where to write the files (made if missing; it must be empty)"},
    {"json", "", "print the files written as JSON"},
};

const CommandHelp kHelp = {
    "avatara unpack PACKAGE.avatara --out FOLDER [--json]",
    "Writes every entry of the package under FOLDER: the description as FOLDER/avatar.xml, the\n"
    "face, speech and skeleton files where it names them, the meshes as Avatara mesh files\n"
    "(meshes/*.amesh) and the motion database, if it holds one, as motion/gestures.db. The\n"
    "folder is an avatar like any other: open it, edit it, pack it again with avatara export."};

}  // namespace

int runUnpack(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("unpack", args, kFlags, kHelp, flags, true)) return *exit;
  if (flags.positional().size() != 1) return usageError("unpack", "give one package to unpack");
  const auto out = flags.get("out");
  if (!out || out->empty()) return usageError("unpack", "--out FOLDER is required");
  auto written = package::unpackPackage(flags.positional()[0], *out);
  if (!written) return fail("unpack", written.error().message);
  if (!flags.has("json")) {
    std::cout << (std::filesystem::path(*out) / package::kDescriptionEntry).string() << "\n";
    return kExitOk;
  }
  JsonWriter json;
  json.beginObject().key("description").value((std::filesystem::path(*out) / package::kDescriptionEntry).string()).key("files").beginArray();
  for (const auto& f : *written) json.value(f.string());
  json.endArray().endObject();
  std::cout << json.text() << "\n";
  return kExitOk;
}

}  // namespace avatara::cli
