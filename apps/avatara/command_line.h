// What the subcommands share: flag parsing with --help, loading an avatar with the plugins
// this program links, and reporting errors as one line with a non-zero exit.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/number.h"
#include "runtime/core/result.h"
#include "runtime/model/avatar.h"

namespace avatara::cli {

// Exit codes: 0 success, 1 the input was bad or the work failed, 2 the command line was wrong.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

struct FlagSpec {
  std::string name;         // without the leading "--"
  std::string valueName;    // empty for a switch
  std::string help;
};

class Flags {
 public:
  // Parses "--name value", "--name=value" and switches; unknown flags and missing values are
  // errors. --help is always accepted.
  // With `positional`, arguments that are not flags are kept in order instead of refused.
  static Result<Flags> parse(const std::vector<std::string>& args, const std::vector<FlagSpec>& specs, bool positional = false);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  // Every value of a flag given more than once, in order.
  std::vector<std::string> getAll(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  bool wantsHelp() const { return has("help"); }

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> all_;
  std::vector<std::string> positional_;
};

std::string usage(const std::string& synopsis, const std::string& summary, const std::vector<FlagSpec>& specs);

// How every command begins: its flags parsed into `flags`; with --help the usage printed. Gives
// the exit code when the command is done already (help, or a bad command line), else nothing.
struct CommandHelp {
  std::string synopsis, summary;
};
std::optional<int> parseCommand(const std::string& command, const std::vector<std::string>& args, const std::vector<FlagSpec>& specs,
                                const CommandHelp& help, Flags& flags, bool positional = false);

// A numeric flag within [lo, hi]: absent, `out` keeps its value and the answer is true; given
// but not a number in range, false (the caller says what was expected).
template <typename T>
bool numberFlag(const Flags& flags, const std::string& name, double lo, double hi, T& out) {
  const auto text = flags.get(name);
  if (!text) return true;
  double value = 0;
  if (!parseNumber(*text, value) || value < lo || value > hi) return false;
  out = T(value);
  return true;
}

// "WxH" with each side in 16..8192, or nothing.
std::optional<std::pair<int, int>> parseSize(const std::string& text);

// A data file named on the command line: as given when it exists, else through the data
// search path ($AVATARA_DATA_PATH, then the system folders), e.g. "BVH/01_01.bvh".
Result<std::string> resolveDataArgument(const std::string& name);

// Loads an avatar description with the assimp importer and the environment's data path.
Result<model::Avatar> loadAvatarFile(const std::string& file);
// The avatar --avatar names, loaded into `avatar`; or the exit code: the usage error when the
// flag is missing, the failure when the file does not load.
std::optional<int> loadAvatarFlag(const std::string& command, const Flags& flags, std::optional<model::Avatar>& avatar);

// The motion database to gesture from: --motion-db, or the one an .avatara package carries.
std::optional<std::string> motionDatabaseFlag(const Flags& flags, const model::Avatar& avatar);

// Progress of long work on stderr: a line rewritten in place on a terminal, a line per quarter
// otherwise (logs stay readable).
void reportProgress(const std::string& what, std::size_t done, std::size_t total);

// Prints "avatara <command>: message" to stderr and returns kExitFailure.
int fail(const std::string& command, const std::string& message);
int usageError(const std::string& command, const std::string& message);

int runInfo(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);
int runUnpack(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runFace(const std::vector<std::string>& args);
int runBvh(const std::vector<std::string>& args);
int runLipsync(const std::vector<std::string>& args);
int runRig(const std::vector<std::string>& args);
int runPlay(const std::vector<std::string>& args);
int runSay(const std::vector<std::string>& args);
int runSchedule(const std::vector<std::string>& args);
int runRead(const std::vector<std::string>& args);
int runDb(const std::vector<std::string>& args);
int runLiveHelp(const std::vector<std::string>& args);

}  // namespace avatara::cli
