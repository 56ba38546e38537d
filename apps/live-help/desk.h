// The help desk every visitor talks to: the avatar exported once for the page (.glb with its
// face as morph targets), its recipes, one pipeline (parse, recommend, tts, lipsync, compile)
// that all visitors' answers go down, the motion database its gestures come from, and the
// behaviour clips the page plays between answers. A turn of the dialogue is performed sentence
// by sentence: each compiled sentence is played by the runtime's PerformancePlayer, sampled, and
// handed on as a packet (clip_packet.h) while the next is still being synthesised. No Qt here:
// the server, the console and the benchmarks use it alike.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "dialogue/conversation.h"
#include "dialogue/recipes.h"
#include "runtime/core/result.h"

namespace avatara::livehelp {

struct DeskOptions {
  std::filesystem::path avatar;   // a description or an .avatara package
  std::filesystem::path recipes;  // a folder of recipe files, or one
  std::optional<std::filesystem::path> motionDatabase;  // default: the one a package carries
  double framesPerSecond = 30.0;
  std::function<void(const std::string& what, std::size_t done, std::size_t total)> progress;
};

// What a performed turn was, for logs, the bench and the tests.
struct Performed {
  std::size_t sentences = 0;
  double duration = 0.0;  // seconds of speech and motion
  double firstPacketSeconds = 0.0;  // from the call to the first packet handed on
  std::vector<std::string> warnings;
  bool stopped = false;  // the deliverer asked to stop (barge-in)
};

class Desk {
 public:
  static Result<std::unique_ptr<Desk>> open(const DeskOptions& options);
  ~Desk();

  const dialogue::RecipeBook& recipes() const;
  // The avatar as the page loads it, and the names of its morph targets (packets index them).
  const std::string& glb() const;
  const std::vector<std::string>& targetNames() const;
  // The clips of listening, thinking and idling (packets of type "clip").
  const std::map<std::string, std::string>& behaviourClips() const;
  std::string name(const std::string& language) const;

  // Performs the turn's script; `deliver` gets each sentence's packet in order and returns false
  // to stop (the visitor interrupted): what is still in the pipeline is dropped.
  Result<Performed> perform(const dialogue::Turn& turn, std::uint32_t answer,
                            const std::function<bool(std::string packet, const std::string& text)>& deliver) const;

 private:
  Desk();
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace avatara::livehelp
