// avatara-live-help (also `avatara live-help`): the paper's application — a web page where a
// visitor talks with the avatar at a help desk, in English or Mandarin, the dialogue driven by
// discourse recipes. Or, with --console, the recipes tried on a terminal.
#include <QCoreApplication>
#include <QHostAddress>

#include <iostream>

#include "apps/avatara/command_line.h"
#include "apps/live-help/console.h"
#include "apps/live-help/desk.h"
#include "apps/live-help/server.h"
#include "apps/live-help/voice_input.h"
#include "dialogue/recipes.h"
#include "runtime/core/build_config.h"

using namespace avatara;

namespace {

const std::vector<cli::FlagSpec> kFlags = {
    {"avatar", "FILE", "the avatar: a description or an .avatara package (its motion database gives the gestures)"},
    {"recipes", "DIR|FILE", "discourse recipes, one file per language (default: the sample library desk)"},
    {"motion-db", "FILE", "a motion database to gesture from (default: the one the package holds)"},
    {"port", "N", "the port to serve on (default 8080; 0: any free one, printed)"},
    {"host", "ADDRESS", "the address to bind (default 127.0.0.1; 0.0.0.0 opens it to the network)"},
    {"web", "DIR", "the page's folder (default: the built-in one)"},
    {"three", "DIR", "three.js's npm package folder, served under /vendor/three/"},
    {"no-voice", "", "no spoken questions (pocketsphinx is not loaded)"},
    {"max-visitors", "N", "visitors at once (default 500)"},
    {"verbose", "", "a line on standard error for each visitor who comes and goes"},
    {"console", "", "no server: the recipes on the terminal, a line per turn"},
    {"lang", "en|zh", "with --console: the language to start in (default en)"},
    {"json", "", "with --console: each turn as a line of JSON"},
};

const cli::CommandHelp kHelp = {
    "avatara live-help --avatar FILE [--recipes DIR] [--port 8080] [--host 127.0.0.1]\n"
    "       avatara live-help --console [--recipes DIR] [--lang en|zh] [--json]",
    "Serves the live-help page: visitors talk with the avatar in English or Mandarin (typed, or\n"
    "spoken in English), the dialogue driven by the recipes (docs/dialogue.md), each answer\n"
    "spoken, lip-synced and gestured sentence by sentence (docs/live-help.md)."};

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  cli::Flags flags;
  if (auto exit = cli::parseCommand("live-help", args, kFlags, kHelp, flags)) return *exit;
  const std::string recipes = flags.get("recipes").value_or(std::string(AVATARA_SOURCE_DIR) + "/samples/dialogue/library");

  if (flags.has("console")) {
    auto book = dialogue::loadRecipeBook(recipes);
    if (!book) return cli::fail("live-help", book.error().message);
    livehelp::ConsoleOptions options;
    options.language = flags.get("lang").value_or("en");
    options.json = flags.has("json");
    if (!book->language(options.language)) return cli::usageError("live-help", "--lang: the recipes have no '" + options.language + "'");
    return livehelp::runConsole(*book, options, std::cin, std::cout);
  }
  for (const char* consoleOnly : {"lang", "json"})
    if (flags.has(consoleOnly)) return cli::usageError("live-help", std::string("--") + consoleOnly + " is for --console");
  const auto avatar = flags.get("avatar");
  if (!avatar) return cli::usageError("live-help", "--avatar FILE is required (or --console)");
  int port = 8080, maxVisitors = 500;
  if (!cli::numberFlag(flags, "port", 0, 65535, port)) return cli::usageError("live-help", "--port must be 0..65535");
  if (!cli::numberFlag(flags, "max-visitors", 1, 100000, maxVisitors)) return cli::usageError("live-help", "--max-visitors must be 1..100000");
  const QHostAddress host(QString::fromStdString(flags.get("host").value_or("127.0.0.1")));
  if (host.isNull()) return cli::usageError("live-help", "--host must be an IP address, got '" + *flags.get("host") + "'");

  int qtArgc = 1;
  QCoreApplication app(qtArgc, argv);
  livehelp::DeskOptions deskOptions;
  deskOptions.avatar = *avatar;
  deskOptions.recipes = recipes;
  if (auto db = flags.get("motion-db")) deskOptions.motionDatabase = *db;
  deskOptions.progress = cli::reportProgress;
  auto desk = livehelp::Desk::open(deskOptions);
  if (!desk) return cli::fail("live-help", desk.error().message);

  std::unique_ptr<livehelp::VoiceInput> voice;
  if (!flags.has("no-voice")) {
    if (const dialogue::RecipeSet* english = (*desk)->recipes().language("en")) {
      auto made = livehelp::VoiceInput::create(*english);
      if (made) voice = std::move(made).value();
      else std::cerr << "avatara live-help: warning: no voice input: " << made.error().message << "\n";
    }
  }

  livehelp::ServerOptions options;
  options.mounts = {{"/", flags.get("web").value_or(std::string(AVATARA_SOURCE_DIR) + "/apps/live-help/web")},
                    {"/vendor/three/", flags.get("three").value_or(std::string(AVATARA_SOURCE_DIR) + "/tests/web/node_modules/three")}};
  options.maxVisitors = maxVisitors;
  options.verbose = flags.has("verbose");
  livehelp::LiveHelpServer server(**desk, voice.get(), options);
  const quint16 bound = server.listen(host, quint16(port));
  if (bound == 0) return cli::fail("live-help", "cannot listen on " + host.toString().toStdString() + ":" + std::to_string(port));
  const QString shown = host.protocol() == QAbstractSocket::IPv6Protocol ? "[" + host.toString() + "]" : host.toString();
  std::cout << "live-help: serving http://" << shown.toStdString() << ":" << bound << "/" << std::endl;
  return app.exec();
}
