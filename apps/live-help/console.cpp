#include "apps/live-help/console.h"

#include <iostream>

#include "dialogue/conversation.h"
#include "runtime/core/json_writer.h"
#include "runtime/core/text.h"

namespace avatara::livehelp {

namespace {

void show(const dialogue::Turn& turn, const ConsoleOptions& options, std::ostream& out) {
  if (!options.json) {
    out << "avatar> " << turn.text << "\n" << std::flush;
    return;
  }
  JsonWriter json(true);
  json.beginObject();
  json.key("intent").value(turn.intent).key("language").value(turn.language).key("text").value(turn.text);
  json.key("script").value(turn.script);
  json.key("recipe").value(turn.recipe).key("step").value(turn.step);
  json.key("slots").beginObject();
  for (const auto& [slot, value] : turn.filled) json.key(slot).value(value);
  json.endObject();
  json.key("ends").value(turn.ends);
  json.endObject();
  out << json.text() << std::flush;
}

}  // namespace

int runConsole(const dialogue::RecipeBook& book, const ConsoleOptions& options, std::istream& in, std::ostream& out) {
  dialogue::Conversation conversation(book, options.language);
  show(conversation.arrive(), options, out);
  std::string line;
  while (std::getline(in, line)) {
    const std::string_view said = trimmed(line);
    if (said == "/quit") break;
    if (said.starts_with("/lang")) {
      const std::string language(trimmed(said.substr(5)));
      if (!conversation.setLanguage(language)) {
        std::cerr << "live-help: no recipes in '" << language << "'; the book has";
        for (const auto& [code, set] : book.languages) std::cerr << " " << code;
        std::cerr << "\n";
        continue;
      }
      show(conversation.arrive(), options, out);
      continue;
    }
    const dialogue::Turn turn = conversation.respond(said);
    show(turn, options, out);
    if (turn.ends) return 0;
  }
  show(conversation.leave(), options, out);
  return 0;
}

}  // namespace avatara::livehelp
