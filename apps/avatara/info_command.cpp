// avatara info: what an avatar is made of, for people (text) and programs (--json).
#include <iostream>

#include "apps/avatara/command_line.h"
#include "apps/avatara/package_report.h"
#include "runtime/model/avatar_report.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {
    {"avatar", "FILE", "avatar description (XML) or .avatara package"},
    {"json", "", "print JSON instead of text"},
};

const CommandHelp kHelp = {
    "avatara info --avatar FILE [--json]",
    "Loads an avatar description and prints its parts, meshes (vertex and triangle counts),\n"
    "regions, landmarks, materials, units and bounding box; for a package, also what it holds\n"
    "(its entries, their kinds and sizes; in --json as \"package\")."};

}  // namespace

int runInfo(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("info", args, kFlags, kHelp, flags)) return *exit;
  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("info", flags, avatar)) return *exit;
  const std::string file = *flags.get("avatar");
  std::optional<package::PackageInfo> held;
  if (package::isPackageFile(file)) {
    auto info = package::readPackageInfo(file);
    if (!info) return fail("info", info.error().message);
    held = std::move(*info);
  }
  if (!flags.has("json")) {
    std::cout << model::avatarReportText(*avatar);
    if (held) std::cout << packageText(*held);
    return kExitOk;
  }
  std::string report = model::avatarReportJson(*avatar);
  // The package's entries as one more member of the report's object.
  if (const auto close = report.find_last_of('}'); held && close != std::string::npos)
    report.insert(close, ",\"package\":" + packageJson(*held));
  std::cout << report;
  return kExitOk;
}

}  // namespace avatara::cli
