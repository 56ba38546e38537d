// avatara live-help: the help-desk service is its own program (it links Qt's HTTP server and
// WebSockets, which no other command needs); this runs it with the same arguments, as git runs
// its git-<command> programs. It is looked for beside this program, then in the build tree's
// apps/live-help/.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "apps/avatara/command_line.h"

namespace avatara::cli {

int runLiveHelp(const std::vector<std::string>& args) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path here = ec ? std::filesystem::path(".") : self.parent_path();
  std::filesystem::path program;
  for (const auto& candidate : {here / "avatara-live-help", here.parent_path() / "live-help" / "avatara-live-help"})
    if (std::filesystem::exists(candidate, ec)) {
      program = candidate;
      break;
    }
  if (program.empty()) return fail("live-help", "avatara-live-help is not installed beside " + here.string());
  std::vector<char*> argv;
  std::string name = program.string();
  argv.push_back(name.data());
  std::vector<std::string> copies = args;
  for (std::string& a : copies) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(name.c_str(), argv.data());
  return fail("live-help", "cannot run " + name + ": " + std::strerror(errno));
}

}  // namespace avatara::cli
