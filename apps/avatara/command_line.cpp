#include "apps/avatara/command_line.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include "package/package.h"
#include "plugins/assimp/assimp_importer.h"
#include "runtime/core/data_path.h"
#include "runtime/model/avatar_description.h"

namespace avatara::cli {

Result<Flags> Flags::parse(const std::vector<std::string>& args, const std::vector<FlagSpec>& specs, bool positional) {
  Flags flags;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      flags.values_["help"] = "";
      continue;
    }
    if (arg.rfind("--", 0) != 0) {
      if (!positional) return Error{"unexpected argument '" + arg + "'"};
      flags.positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inlineValue;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const FlagSpec* spec = nullptr;
    for (const FlagSpec& s : specs)
      if (s.name == name) spec = &s;
    if (!spec) return Error{"unknown flag '--" + name + "' (see --help)"};
    if (spec->valueName.empty()) {
      if (inlineValue) return Error{"flag '--" + name + "' takes no value"};
      flags.values_[name] = "";
    } else if (inlineValue) {
      flags.values_[name] = *inlineValue;
    } else {
      if (i + 1 >= args.size()) return Error{"flag '--" + name + "' needs a value (" + spec->valueName + ")"};
      flags.values_[name] = args[++i];
    }
    flags.all_[name].push_back(flags.values_[name]);
  }
  return flags;
}

std::optional<int> parseCommand(const std::string& command, const std::vector<std::string>& args, const std::vector<FlagSpec>& specs,
                                const CommandHelp& help, Flags& flags, bool positional) {
  auto parsed = Flags::parse(args, specs, positional);
  if (!parsed) return usageError(command, parsed.error().message);
  if (parsed->wantsHelp()) {
    std::cout << usage(help.synopsis, help.summary, specs);
    return kExitOk;
  }
  flags = std::move(*parsed);
  return std::nullopt;
}

std::optional<std::string> Flags::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Flags::getAll(const std::string& name) const {
  auto it = all_.find(name);
  return it == all_.end() ? std::vector<std::string>{} : it->second;
}

std::string usage(const std::string& synopsis, const std::string& summary, const std::vector<FlagSpec>& specs) {
  std::ostringstream out;
  out << "usage: " << synopsis << "\n\n" << summary << "\n\noptions:\n";
  for (const FlagSpec& s : specs) {
    std::string left = "  --" + s.name + (s.valueName.empty() ? "" : " " + s.valueName);
    out << left << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << s.help << "\n";
  }
  out << "  --help                    show this help\n";
  return out.str();
}

std::optional<std::pair<int, int>> parseSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, tail = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &tail) != 3 || x != 'x') return std::nullopt;
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return std::nullopt;
  return std::make_pair(w, h);
}

Result<std::string> resolveDataArgument(const std::string& name) {
  std::error_code ec;
  // Anything at that path is what the user meant (a folder is then refused by its reader).
  if (std::filesystem::exists(name, ec)) return name;
  auto found = DataSearchPath::fromEnvironment().resolve(name, std::filesystem::current_path(ec) / ".");
  if (!found) return errorAt(name, found.error().message);
  return found->string();
}

Result<model::Avatar> loadAvatarFile(const std::string& file) {
  const plugins::AssimpImporter importer;
  // A description, or an .avatara package (read from itself alone).
  return package::loadAvatar(file, importer, DataSearchPath::fromEnvironment());
}

std::optional<int> loadAvatarFlag(const std::string& command, const Flags& flags, std::optional<model::Avatar>& avatar) {
  const auto file = flags.get("avatar");
  if (!file || file->empty()) return usageError(command, "--avatar FILE is required");
  auto loaded = loadAvatarFile(*file);
  if (!loaded) return fail(command, loaded.error().message);
  avatar = std::move(*loaded);
  return std::nullopt;
}

std::optional<std::string> motionDatabaseFlag(const Flags& flags, const model::Avatar& avatar) {
  if (auto given = flags.get("motion-db")) return given;
  if (auto packaged = package::packagedMotionDatabase(avatar.description.parent_path())) return packaged->string();
  return std::nullopt;
}

void reportProgress(const std::string& what, std::size_t done, std::size_t total) {
  static const bool terminal = isatty(STDERR_FILENO);
  if (terminal) {
    std::cerr << "\r" << what << " " << done << "/" << total << (done == total ? "\n" : "") << std::flush;
    return;
  }
  const std::size_t quarter = std::max<std::size_t>(1, total / 4);
  if (done == total || done % quarter == 0) std::cerr << what << " " << done << "/" << total << "\n";
}

int fail(const std::string& command, const std::string& message) {
  std::cerr << "avatara " << command << ": " << message << "\n";
  return kExitFailure;
}

int usageError(const std::string& command, const std::string& message) {
  std::cerr << "avatara " << command << ": " << message << "\n";
  return kExitUsage;
}

}  // namespace avatara::cli
