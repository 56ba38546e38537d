// avatara — batch work on avatars from the command line, one subcommand per job (like git).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "apps/avatara/command_line.h"
#include "runtime/core/build_config.h"

namespace {

constexpr const char* kHelp = R"(usage: avatara <command> [options]

Avatara builds and plays 3D avatars that talk and gesture.

commands:
  info      describe an avatar: parts, meshes, regions, landmarks, bounds
  render    render an avatar to a PNG (face, bust or body view)
  face      pose the muscle face (expression, viseme, action units), render, measure, export
  export    write the avatar as one .avatara package, or as glTF 2.0 (.glb, with a spoken sentence) or VRM 1.0
  unpack    write an .avatara package's files back out as an editable folder
  bvh info  describe a BVH motion-capture file
  rig       fit the biped skeleton to the avatar's body and keep its markers
  lipsync   align a recording with its transcript: its words and visemes as a control protocol
  play      retarget a BVH clip onto the avatar and render it (mp4 or PNG frames)
  say       make the avatar perform a sentence or script (espeak-ng, English or Mandarin) to an mp4
  schedule  run a sentence or script through the pipeline and write the XML control protocol
  read      show how Chinese text is read aloud: its words and their pinyin
  db        the motion database: init, import, segment, annotate, list, query, build-graph,
            splice, check
  live-help serve the help desk: a web page where visitors talk with the avatar (--console:
            the recipes on the terminal)

Run 'avatara <command> --help' for a command's options.
Data files named in avatar descriptions are searched in the description's folder, then in
$AVATARA_DATA_PATH (colon-separated folders), then in the system data folders.
)";

}  // namespace

int dispatch(std::vector<std::string> args);

// Nothing a user does may end in std::terminate: an exception that escapes a command (memory
// the machine does not have, a library's error) is reported as the command's failure.
int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const std::string command = args.empty() ? "" : args[0];
  try {
    const int code = dispatch(std::move(args));
    // What went to standard output must have arrived: a full disk or /dev/full behind it is a
    // failure, not a success with the output lost.
    std::cout.flush();
    errno = 0;
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      std::cerr << "avatara " << command << ": cannot write to standard output" << (errno ? std::string(": ") + std::strerror(errno) : "")
                << "\n";
      return avatara::cli::kExitFailure;
    }
    return code;
  } catch (const std::bad_alloc&) {
    std::cerr << "avatara " << command << ": out of memory (the input asks for more than this machine has; docs/limits.md)\n";
  } catch (const std::exception& e) {
    std::cerr << "avatara " << command << ": " << e.what() << "\n";
  }
  return avatara::cli::kExitFailure;
}

int dispatch(std::vector<std::string> args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kHelp;
    return args.empty() ? avatara::cli::kExitUsage : avatara::cli::kExitOk;
  }
  if (args[0] == "--version") {
    std::cout << "avatara " << avatara::kVersion << "\n";
    return avatara::cli::kExitOk;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "info") return avatara::cli::runInfo(args);
  if (command == "export") return avatara::cli::runExport(args);
  if (command == "unpack") return avatara::cli::runUnpack(args);
  if (command == "render") return avatara::cli::runRender(args);
  if (command == "face") return avatara::cli::runFace(args);
  if (command == "bvh") return avatara::cli::runBvh(args);
  if (command == "rig") return avatara::cli::runRig(args);
  if (command == "play") return avatara::cli::runPlay(args);
  if (command == "lipsync") return avatara::cli::runLipsync(args);
  if (command == "say") return avatara::cli::runSay(args);
  if (command == "schedule") return avatara::cli::runSchedule(args);
  if (command == "read") return avatara::cli::runRead(args);
  if (command == "db") return avatara::cli::runDb(args);
  if (command == "live-help") return avatara::cli::runLiveHelp(args);
  std::cerr << "avatara: unknown command '" << command << "' (see avatara --help)\n";
  return avatara::cli::kExitUsage;
}
