// --antialias, as the commands that draw take it: multisample, post-process or none.
#pragma once

#include <optional>
#include <string>

#include "apps/avatara/command_line.h"
#include "render/offscreen_renderer.h"

namespace avatara::cli {

inline FlagSpec antialiasFlag(const std::string& byDefault) {
  return {"antialias", "multisample|post-process|none",
          "how edges are smoothed (default " + byDefault +
              "; post-process smooths a single-sampled picture at a third of multisampling's cost in software)"};
}

// The draw options the flag asks for, or nullopt (with the usage error printed) for a bad value.
inline std::optional<render::DrawOptions> drawOptionsFrom(const Flags& flags, const std::string& command,
                                                          const std::string& byDefault) {
  const auto antialias = render::antialiasFromString(flags.get("antialias").value_or(byDefault));
  if (!antialias) {
    usageError(command, "--antialias must be multisample, post-process or none");
    return std::nullopt;
  }
  render::DrawOptions draw;
  draw.antialias = *antialias;
  return draw;
}

}  // namespace avatara::cli
