// `avatara live-help --console`: the recipes tried on a terminal, no browser, no voice. The
// avatar greets, each line typed is a visitor's turn, "/lang zh" switches the language,
// "/quit" or the end of input says goodbye. With --json every turn is one JSON line (its intent,
// text, script, recipe step and slots) for scripts and tests.
#pragma once

#include <iosfwd>
#include <string>

#include "dialogue/recipes.h"

namespace avatara::livehelp {

struct ConsoleOptions {
  std::string language = "en";
  bool json = false;
};

int runConsole(const dialogue::RecipeBook& book, const ConsoleOptions& options, std::istream& in, std::ostream& out);

}  // namespace avatara::livehelp
