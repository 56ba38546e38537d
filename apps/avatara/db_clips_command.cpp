// avatara db import, segment: clips into the database, and cut into units.
#include <iostream>

#include <QJsonArray>
#include <QJsonObject>

#include "apps/avatara/db_support.h"
#include "apps/avatara/mapping_flags.h"
#include "motiondb/clip_import.h"
#include "plugins/assimp/assimp_clip_importer.h"

namespace avatara::cli::db {

namespace fs = std::filesystem;

int runImport(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("import", args, {{"min", "S", "shortest automatic unit, seconds (default 0.5)"},
                                         {"max", "S", "longest automatic unit, seconds (default 3)"},
                                         kUpFlag,
                                         kUnitFlag},
                        "FILE... [--min S] [--max S] [--up AXIS] [--unit UNIT]",
                        "Imports clips, each in one transaction: BVH and what assimp reads are retargeted onto the\n"
                        "database's skeleton and cut into units at low joint speed; an authored <gesture-clip> becomes\n"
                        "one unit annotated as its file says. A file already imported (same content) is skipped.",
                        c))
    return *done;
  const std::vector<std::string> files(c.flags.positional().begin() + 1, c.flags.positional().end());
  if (files.empty()) return usageError(c.name, "name at least one clip file to import");
  motiondb::SegmentationOptions segmentation;
  if (auto bad = readSegmentation(c, segmentation)) return *bad;
  auto overrides = mappingOverrides(c.flags);
  if (!overrides) return usageError(c.name, overrides.error().message);
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  QJsonArray results;
  const io::ClipImporters importers = plugins::clipImporters();
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto path = resolveDataArgument(files[i]);
    if (!path) return fail(c.name, path.error().message);
    auto clip = motiondb::clipFromFile(*db, *path, importers, *overrides);
    if (!clip) return fail(c.name, clip.error().message);
    clip->segmentation = segmentation;
    auto imported = db->importClip(*clip, [&](const std::string& stage, std::size_t done, std::size_t total) {
      reportProgress("import: " + stage, done, total);
    });
    if (!imported) return fail(c.name, imported.error().message);
    QJsonArray units;
    for (long long u : imported->units) units.append(u);
    results.append(QJsonObject{{"file", q(files[i])}, {"clip", imported->clip}, {"alreadyPresent", imported->alreadyPresent},
                               {"frames", qint64(imported->frames)}, {"units", units}});
    if (!c.flags.has("json")) {
      if (imported->alreadyPresent) std::cout << files[i] << ": already in the database as clip " << imported->clip << "\n";
      else
        std::cout << files[i] << ": clip " << imported->clip << ", " << imported->frames << " frames, "
                  << imported->units.size() << " unit(s)\n";
    }
  }
  if (c.flags.has("json")) print({{"imported", results}});
  return kExitOk;
}

int runSegment(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("segment", args,
                        {{"clip", "N", "cut clip N into units again at low joint speed"},
                         {"min", "S", "shortest unit, seconds (default 0.5)"},
                         {"max", "S", "longest unit, seconds (default 3)"},
                         {"split", "UNIT@FRAME", "split a unit at a clip frame"},
                         {"merge", "A,B", "merge unit A with unit B that follows it"},
                         {"trim", "UNIT", "trim a unit to --first and --last"},
                         {"first", "F", "new first clip frame (with --trim)"},
                         {"last", "F", "new last clip frame (with --trim)"}},
                        "(--clip N [--min S --max S] | --split UNIT@FRAME | --merge A,B | --trim UNIT --first F --last L)",
                        "Cuts clips into units automatically, or edits units by hand; each edit is one transaction.", c))
    return *done;
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  QJsonObject out;
  long long a = 0, b = 0;
  if (auto clip = c.flags.get("clip")) {
    if (!parseId(*clip, a)) return usageError(c.name, "--clip must be a clip id");
    motiondb::SegmentationOptions options;
    if (auto bad = readSegmentation(c, options)) return *bad;
    auto units = db->segment(a, options);
    if (!units) return fail(c.name, units.error().message);
    QJsonArray ids;
    for (long long u : *units) ids.append(u);
    out = {{"clip", a}, {"units", ids}};
    if (!c.flags.has("json")) std::cout << "clip " << a << ": " << units->size() << " unit(s)\n";
  } else if (auto split = c.flags.get("split")) {
    const auto at = split->find('@');
    if (at == std::string::npos || !parseId(split->substr(0, at), a) || !parseId(split->substr(at + 1), b))
      return usageError(c.name, "--split takes UNIT@FRAME, e.g. 12@40");
    auto created = db->split(a, std::size_t(b));
    if (!created) return fail(c.name, created.error().message);
    out = {{"unit", a}, {"created", *created}};
    if (!c.flags.has("json")) std::cout << "unit " << a << " split at frame " << b << "; the rest is unit " << *created << "\n";
  } else if (auto merge = c.flags.get("merge")) {
    const auto comma = merge->find(',');
    if (comma == std::string::npos || !parseId(merge->substr(0, comma), a) || !parseId(merge->substr(comma + 1), b))
      return usageError(c.name, "--merge takes A,B, e.g. 12,13");
    if (auto merged = db->merge(a, b); !merged) return fail(c.name, merged.error().message);
    out = {{"unit", a}, {"merged", b}};
    if (!c.flags.has("json")) std::cout << "unit " << b << " merged into unit " << a << "\n";
  } else if (auto trim = c.flags.get("trim")) {
    long long first = 0, last = 0;
    if (!parseId(*trim, a)) return usageError(c.name, "--trim takes a unit id");
    if (!c.flags.get("first") || !c.flags.get("last") || !parseId(*c.flags.get("first"), first) || !parseId(*c.flags.get("last"), last))
      return usageError(c.name, "--trim needs --first F and --last L (clip frames)");
    if (auto trimmed = db->trim(a, std::size_t(first), std::size_t(last)); !trimmed) return fail(c.name, trimmed.error().message);
    out = {{"unit", a}, {"first", first}, {"last", last}};
    if (!c.flags.has("json")) std::cout << "unit " << a << " now spans frames " << first << ".." << last << "\n";
  } else {
    return usageError(c.name, "say what to do: --clip, --split, --merge or --trim");
  }
  if (c.flags.has("json")) print(out);
  return kExitOk;
}

}  // namespace avatara::cli::db
