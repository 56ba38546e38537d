// avatara db export-eaf, import-eaf: a clip's annotations to and from ELAN (motiondb/elan.h).
#include <iostream>

#include <QJsonArray>
#include <QJsonObject>

#include "apps/avatara/db_support.h"
#include "motiondb/elan.h"

namespace avatara::cli::db {

namespace {

QJsonObject summaryJson(const motiondb::EafSummary& s, const std::string& file) {
  QJsonArray warnings;
  for (const auto& w : s.warnings) warnings.append(q(w));
  return {{"file", q(file)},           {"clip", s.clip},
          {"units", qint64(s.units)},  {"annotations", qint64(s.annotations)},
          {"syncPoints", qint64(s.syncPoints)}, {"warnings", warnings}};
}

}  // namespace

int runExportEaf(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("export-eaf", args,
                        {{"clip", "N", "the clip whose annotations to export"}, {"out", "FILE.eaf", "the ELAN file to write"}},
                        "--clip N --out FILE.eaf",
                        "Writes a clip's units, functions, gesture phases and sync points as an ELAN 3.0 annotation\n"
                        "document (times in milliseconds; the function taxonomy as a controlled vocabulary).",
                        c))
    return *done;
  long long clip = 0;
  const auto clipText = c.flags.get("clip");
  const auto out = c.flags.get("out");
  if (!clipText || !parseId(*clipText, clip)) return usageError(c.name, "--clip N is required (see avatara db list --clips)");
  if (!out) return usageError(c.name, "--out FILE.eaf is required");
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  auto summary = motiondb::exportEaf(*db, clip, *out);
  if (!summary) return fail(c.name, summary.error().message);
  if (c.flags.has("json")) print(summaryJson(*summary, *out));
  else
    std::cout << *out << ": clip " << clip << ", " << summary->units << " unit(s), " << summary->annotations
              << " annotation(s), " << summary->syncPoints << " sync point(s)\n";
  return kExitOk;
}

int runImportEaf(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("import-eaf", args, {{"clip", "N", "the clip the annotations belong to (default: the one the file names)"}},
                        "FILE.eaf [--clip N]",
                        "Replaces a clip's units and their annotations by those of an ELAN file, in one transaction:\n"
                        "the 'unit' tier (or else the 'function' tier) gives the units, 'function' their functions\n"
                        "(from the taxonomy), 'phase' and 'sync' their sync points. Unknown tiers are skipped with a\n"
                        "warning; an unknown function or phase is an error and nothing is written.",
                        c))
    return *done;
  if (c.flags.positional().size() < 2) return usageError(c.name, "name the .eaf file to import");
  const std::string file = c.flags.positional()[1];
  std::optional<long long> clip;
  if (const auto clipText = c.flags.get("clip")) {
    long long id = 0;
    if (!parseId(*clipText, id)) return usageError(c.name, "--clip takes a clip id");
    clip = id;
  }
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  auto summary = motiondb::importEaf(*db, file, clip);
  if (!summary) return fail(c.name, summary.error().message);
  if (c.flags.has("json")) print(summaryJson(*summary, file));
  else {
    for (const auto& w : summary->warnings) std::cerr << file << ": " << w << "\n";
    std::cout << file << ": clip " << summary->clip << " now has " << summary->units << " unit(s), " << summary->annotations
              << " annotation(s), " << summary->syncPoints << " sync point(s)\n";
  }
  return kExitOk;
}

}  // namespace avatara::cli::db
