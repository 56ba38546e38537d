// avatara info: what an avatar is made of, for people (text) and programs (--json).
#include <iostream>

#include "apps/avatara/command_line.h"
#include "runtime/model/avatar_report.h"

namespace avatara::cli {

namespace {

const std::vector<FlagSpec> kFlags = {
    {"avatar", "FILE", "avatar description (XML)"},
    {"json", "", "print JSON instead of text"},
};

const CommandHelp kHelp = {
    "avatara info --avatar FILE [--json]",
    "Loads an avatar description and prints its parts, meshes (vertex and triangle counts),\n"
    "regions, landmarks, materials, units and bounding box."};

}  // namespace

int runInfo(const std::vector<std::string>& args) {
  Flags flags;
  if (auto exit = parseCommand("info", args, kFlags, kHelp, flags)) return *exit;
  std::optional<model::Avatar> avatar;
  if (auto exit = loadAvatarFlag("info", flags, avatar)) return *exit;
  std::cout << (flags.has("json") ? model::avatarReportJson(*avatar) : model::avatarReportText(*avatar));
  return kExitOk;
}

}  // namespace avatara::cli
