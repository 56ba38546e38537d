// avatara db annotate, list, query: the units and what they perform.
#include <algorithm>
#include <iostream>

#include <QJsonArray>
#include <QJsonObject>

#include "apps/avatara/db_support.h"
#include "runtime/body/keyframe_clip.h"

namespace avatara::cli::db {

namespace fs = std::filesystem;

int runAnnotate(const std::vector<std::string>& args) {
  std::vector<FlagSpec> specs = {{"unit", "N", "the unit to annotate"},
                                 {"function", "NAME", "communicative function from the taxonomy (see: db list --functions)"},
                                 {"intensity", "X", "0..1 (default 1)"},
                                 {"annotator", "NAME", "who annotates (default $USER)"},
                                 {"note", "TEXT", "a free note"}};
  for (const char* sync : body::kSyncPoints) specs.push_back({sync, "S", std::string("sync point ") + sync + ", seconds from the unit's start"});
  Command c;
  if (auto done = parse("annotate", args, specs, "--unit N --function NAME [--intensity X] [--stroke S ...]",
                        "Annotates a unit with a communicative function and its BML sync points, in one transaction.", c))
    return *done;
  long long unit = 0;
  const auto function = c.flags.get("function");
  if (!c.flags.get("unit") || !parseId(*c.flags.get("unit"), unit)) return usageError(c.name, "--unit N is required");
  if (!function) return usageError(c.name, "--function NAME is required");
  double intensity = 1;
  if (!numberFlag(c.flags, "intensity", 0, 1, intensity))
    return usageError(c.name, "--intensity must be within 0..1");
  std::map<std::string, float> phases;
  for (const char* sync : body::kSyncPoints)
    if (auto v = c.flags.get(sync)) {
      double s = 0;
      if (!parseNumber(*v, s) || s < 0) return usageError(c.name, std::string("--") + sync + " must be seconds ≥ 0");
      phases[sync] = float(s);
    }
  const char* user = std::getenv("USER");
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  auto id = db->annotate(unit, *function, float(intensity), c.flags.get("annotator").value_or(user ? user : ""),
                         c.flags.get("note").value_or(""), phases);
  if (!id) return fail(c.name, id.error().message);
  if (c.flags.has("json")) print({{"annotation", *id}, {"unit", unit}, {"function", q(*function)}});
  else std::cout << "unit " << unit << ": " << *function << " (annotation " << *id << ")\n";
  return kExitOk;
}

int runList(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("list", args, {{"clips", "", "list clips (the default lists clips and units)"},
                                       {"units", "", "list units"},
                                       {"functions", "", "list the communicative-function taxonomy"}},
                        "[--clips | --units | --functions]", "Lists what the database holds.", c))
    return *done;
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  const bool all = !c.flags.has("clips") && !c.flags.has("units") && !c.flags.has("functions");
  QJsonObject out;
  const bool json = c.flags.has("json");
  if (all || c.flags.has("clips")) {
    auto clips = db->clips();
    if (!clips) return fail(c.name, clips.error().message);
    QJsonArray a;
    for (const auto& clip : *clips) {
      a.append(QJsonObject{{"id", clip.id}, {"name", q(clip.name)}, {"source", q(clip.source)}, {"frames", qint64(clip.frames)},
                           {"hash", q(clip.contentHash)}, {"imported", q(clip.importedAt)}});
      if (!json) std::cout << "clip " << clip.id << "  " << clip.name << "  " << clip.frames << " frames  " << clip.source << "\n";
    }
    out["clips"] = a;
  }
  if (all || c.flags.has("units")) {
    auto units = db->units();
    if (!units) return fail(c.name, units.error().message);
    QJsonArray a;
    for (const auto& u : *units) a.append(unitJson(u, db->framesPerSecond()));
    if (!json) printUnits(*units, db->framesPerSecond());
    out["units"] = a;
  }
  if (c.flags.has("functions")) {
    auto functions = db->functions();
    if (!functions) return fail(c.name, functions.error().message);
    QJsonArray a;
    for (const auto& f : *functions) {
      a.append(QJsonObject{{"name", q(f.name)}, {"type", q(f.gestureType)}, {"description", q(f.description)}, {"units", qint64(f.units)}});
      if (!json) std::cout << f.name << "  " << (f.gestureType.empty() ? "-" : f.gestureType) << "  " << f.units << " unit(s)  " << f.description << "\n";
    }
    out["functions"] = a;
  }
  if (json) print(out);
  return kExitOk;
}

int runQuery(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("query", args, {{"function", "NAME", "the communicative function"}}, "--function NAME",
                        "Lists the units annotated with a function, with their intensities and sync points.", c))
    return *done;
  const auto function = c.flags.get("function");
  if (!function) return usageError(c.name, "--function NAME is required");
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  // A function outside the taxonomy is a mistake, not a function nobody performs yet.
  auto functions = db->functions();
  if (!functions) return fail(c.name, functions.error().message);
  if (std::none_of(functions->begin(), functions->end(), [&](const auto& f) { return f.name == *function; })) {
    std::string known;
    for (const auto& f : *functions) known += (known.empty() ? "" : ", ") + f.name;
    return fail(c.name, "'" + *function + "' is not a communicative function of " + c.db + " (known: " + known + ")");
  }
  auto units = db->units(std::nullopt, *function);
  if (!units) return fail(c.name, units.error().message);
  if (c.flags.has("json")) {
    QJsonArray a;
    for (const auto& u : *units) a.append(unitJson(u, db->framesPerSecond()));
    print({{"function", q(*function)}, {"units", a}});
  } else {
    if (units->empty()) std::cout << "no unit performs '" << *function << "'\n";
    printUnits(*units, db->framesPerSecond());
  }
  return kExitOk;
}

}  // namespace avatara::cli::db
