// avatara db: build and inspect a motion database — init, import, segment, annotate, list,
// query, build-graph, splice, check. Every command takes the database file first and --json
// for programs; imports and graph builds report progress on stderr.
#include <cmath>
#include <iostream>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "motiondb/clip_import.h"
#include "plugins/assimp/assimp_clip_importer.h"
#include "apps/avatara/command_line.h"
#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "runtime/body/bvh.h"
#include "runtime/body/keyframe_clip.h"
#include "runtime/body/rig.h"
#include "runtime/motion/splicer.h"

namespace avatara::cli {

namespace {

namespace fs = std::filesystem;
using motiondb::Database;

constexpr const char* kDbHelp = R"(usage: avatara db <command> DB [options]

The motion database (SQLite): captured and authored clips on the avatar's biped, cut into
units, annotated with communicative functions and gesture phases, with a transition graph.

commands:
  init         make a new database for an avatar's skeleton
  import       import clips: BVH, anything assimp reads, authored <gesture-clip> XML
  segment      cut a clip into units again, or split, merge and trim units by hand
  annotate     give a unit a communicative function, an intensity and sync points
  list         clips, units or the function taxonomy
  query        units that perform a function
  build-graph  find the transitions between units (Kovar motion graph)
  splice       splice units for gesture requests into one motion (BVH)
  check        SQLite's integrity check and the database's own consistency checks

Run 'avatara db <command> --help' for a command's options.
)";

void print(const QJsonObject& o) { std::cout << QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString(); }
QString q(const std::string& s) { return QString::fromStdString(s); }

bool parseId(const std::string& text, long long& out) { return parseNumber(text, out) && out >= 0; }

// Parses the command line; with --help prints usage and returns nothing with exit 0.
struct Command {
  std::string name;
  Flags flags;
  std::string db;
};

std::optional<int> parse(const std::string& name, const std::vector<std::string>& args, std::vector<FlagSpec> specs,
                         const std::string& synopsis, const std::string& summary, Command& out) {
  specs.push_back({"json", "", "print the result as JSON"});
  auto flags = Flags::parse(args, specs, true);
  const std::string command = "db " + name;
  if (!flags) return usageError(command, flags.error().message);
  if (flags->wantsHelp()) {
    std::cout << usage("avatara db " + name + " DB " + synopsis, summary, specs);
    return kExitOk;
  }
  if (flags->positional().empty()) return usageError(command, "the database file is required (avatara db " + name + " DB ...)");
  out.name = command;
  out.db = flags->positional().front();
  out.flags = std::move(*flags);
  return std::nullopt;
}

// --min and --max of import and segment: the shortest and longest automatic unit.
std::optional<int> readSegmentation(const Command& c, motiondb::SegmentationOptions& options) {
  if (!numberFlag(c.flags, "min", 1e-3, 600.0, options.minSeconds)) return usageError(c.name, "--min must be seconds > 0");
  if (!numberFlag(c.flags, "max", options.minSeconds + 1e-3, 3600.0, options.maxSeconds))
    return usageError(c.name, "--max must be seconds > --min");
  return std::nullopt;
}

QJsonObject unitJson(const motiondb::UnitRow& u, float fps) {
  QJsonArray annotations;
  for (const auto& a : u.annotations)
    annotations.append(QJsonObject{{"id", a.id}, {"function", q(a.function)}, {"intensity", a.intensity},
                                   {"annotator", q(a.annotator)}, {"note", q(a.note)}, {"created", q(a.createdAt)}});
  QJsonObject phases;
  for (const auto& [name, frame] : u.phases) phases[q(name)] = double(frame - float(u.first)) / fps;
  return {{"id", u.id}, {"clip", u.clip}, {"clipName", q(u.clipName)}, {"kind", q(u.kind)}, {"first", qint64(u.first)},
          {"last", qint64(u.last)}, {"seconds", double(u.last - u.first) / fps}, {"annotations", annotations},
          {"phases", phases}};
}

void printUnits(const std::vector<motiondb::UnitRow>& units, float fps) {
  for (const auto& u : units) {
    std::cout << "unit " << u.id << "  clip " << u.clip << " (" << u.clipName << ")  frames " << u.first << ".." << u.last
              << "  " << u.kind;
    for (const auto& a : u.annotations) std::cout << "  " << a.function << "@" << a.intensity;
    if (auto s = u.phases.find("stroke"); s != u.phases.end()) std::cout << "  stroke " << (s->second - float(u.first)) / fps << " s";
    std::cout << "\n";
  }
}

int runInit(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("init", args, {{"avatar", "FILE", "the avatar whose fitted biped the clips are stored on"},
                                       {"fps", "N", "frame rate clips are resampled to (default 30)"}},
                        "--avatar FILE", "Makes a new motion database for the avatar's skeleton; its joint maps come along.", c))
    return *done;
  const auto avatarFile = c.flags.get("avatar");
  if (!avatarFile) return usageError(c.name, "--avatar FILE is required");
  double fps = 30;
  if (!numberFlag(c.flags, "fps", 1, 240, fps)) return usageError(c.name, "--fps must be 1..240");
  auto avatar = loadAvatarFile(*avatarFile);
  if (!avatar) return fail(c.name, avatar.error().message);
  const body::Rig* rig = avatar->rig();
  if (!rig) return fail(c.name, *avatarFile + ": no part has a <skeleton>");
  auto db = Database::create(c.db, fs::path(*avatarFile).parent_path().filename().string(), rig->skeleton,
                             avatar->jointMaps(), float(fps));
  if (!db) return fail(c.name, db.error().message);
  if (c.flags.has("json"))
    print({{"database", q(c.db)}, {"schema", db->schemaVersion()}, {"joints", qint64(db->skeleton().size())}, {"fps", fps}});
  else
    std::cout << c.db << ": new motion database, schema " << db->schemaVersion() << ", " << db->skeleton().size()
              << " joints at " << fps << " fps\n";
  return kExitOk;
}

int runImport(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("import", args, {{"min", "S", "shortest automatic unit, seconds (default 0.5)"},
                                         {"max", "S", "longest automatic unit, seconds (default 3)"}},
                        "FILE... [--min S] [--max S]",
                        "Imports clips, each in one transaction: BVH and what assimp reads are retargeted onto the\n"
                        "database's skeleton and cut into units at low joint speed; an authored <gesture-clip> becomes\n"
                        "one unit annotated as its file says. A file already imported (same content) is skipped.",
                        c))
    return *done;
  const std::vector<std::string> files(c.flags.positional().begin() + 1, c.flags.positional().end());
  if (files.empty()) return usageError(c.name, "name at least one clip file to import");
  motiondb::SegmentationOptions segmentation;
  if (auto bad = readSegmentation(c, segmentation)) return *bad;
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  QJsonArray results;
  const io::ClipImporters importers = plugins::clipImporters();
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto path = resolveDataArgument(files[i]);
    if (!path) return fail(c.name, path.error().message);
    auto clip = motiondb::clipFromFile(*db, *path, importers);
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

int runBuildGraph(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("build-graph", args, {{"window", "K", "frames compared and blended over (default 10)"},
                                              {"threshold", "M", "largest point-cloud distance of a transition, metres rms (default 0.05)"},
                                              {"neighbours", "N", "candidates examined per frame (default 12)"}},
                        "[--window K] [--threshold M] [--neighbours N]",
                        "Finds transitions between all frames of all clips (Kovar motion graph: point-cloud distance over\n"
                        "K frames after 2D alignment, local minima under the threshold, dead ends pruned) and stores\n"
                        "them, replacing the previous graph, in one transaction.",
                        c))
    return *done;
  motiondb::GraphOptions options;
  if (!numberFlag(c.flags, "window", 2, 120, options.window)) return usageError(c.name, "--window must be 2..120 frames");
  if (!numberFlag(c.flags, "threshold", 1e-6, 10.0, options.threshold)) return usageError(c.name, "--threshold must be metres > 0");
  if (!numberFlag(c.flags, "neighbours", 1, 1000, options.neighbours)) return usageError(c.name, "--neighbours must be 1..1000");
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  auto summary = db->buildGraph(options, [](const std::string& stage, std::size_t done, std::size_t total) {
    reportProgress("build-graph: " + stage, done, total);
  });
  if (!summary) return fail(c.name, summary.error().message);
  if (c.flags.has("json"))
    print({{"frames", qint64(summary->frames)}, {"candidates", qint64(summary->candidates)}, {"distances", qint64(summary->distances)},
           {"localMinima", qint64(summary->localMinima)}, {"pruned", qint64(summary->pruned)}, {"transitions", qint64(summary->transitions)}});
  else
    std::cout << summary->frames << " frames: " << summary->transitions << " transitions kept (" << summary->localMinima
              << " local minima, " << summary->pruned << " pruned as dead ends)\n";
  return kExitOk;
}

int runSplice(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("splice", args, {{"request", "FUNCTION@SECONDS[:INTENSITY]", "a gesture whose stroke lands at that time (repeatable)"},
                                         {"duration", "S", "the motion lasts at least this long"},
                                         {"out", "FILE.bvh", "write the spliced motion as BVH"}},
                        "--request greeting@0.5 [--request offer@2.0 ...] [--out seq.bvh]",
                        "Chooses a unit per request and the transitions between them (dynamic programming over\n"
                        "transition cost and timing error), time-warps each so its stroke lands on time, fills gaps\n"
                        "with rest motion, and writes the result.",
                        c))
    return *done;
  std::vector<motion::GestureRequest> requests;
  for (const std::string& r : c.flags.getAll("request")) {
    const auto at = r.find('@');
    motion::GestureRequest g;
    double stroke = 0, intensity = 1;
    const auto colon = r.find(':', at == std::string::npos ? 0 : at);
    if (at == std::string::npos || at == 0 || !parseNumber(r.substr(at + 1, colon == std::string::npos ? std::string::npos : colon - at - 1), stroke) ||
        stroke < 0 || (colon != std::string::npos && (!parseNumber(r.substr(colon + 1), intensity) || intensity < 0 || intensity > 1)))
      return usageError(c.name, "--request takes FUNCTION@SECONDS[:INTENSITY], e.g. greeting@0.5, not '" + r + "'");
    g.function = r.substr(0, at), g.stroke = stroke, g.intensity = float(intensity);
    requests.push_back(g);
  }
  motion::SpliceOptions options;
  double duration = 0;
  if (!numberFlag(c.flags, "duration", 0, 86400, duration)) return usageError(c.name, "--duration must be seconds");
  options.duration = duration;
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  auto library = motiondb::DatabaseUnitLibrary::load(*db);
  if (!library) return fail(c.name, library.error().message);
  auto spliced = motion::splice(**library, requests, options);
  if (!spliced) return fail(c.name, spliced.error().message);
  if (auto out = c.flags.get("out")) {
    if (auto written = body::writeBvh(body::toBvh(db->skeleton(), spliced->clip), *out); !written)
      return fail(c.name, written.error().message);
  }
  QJsonArray units;
  for (const auto& u : spliced->units) {
    units.append(QJsonObject{{"unit", u.unit}, {"function", q(u.function)}, {"start", u.start}, {"stroke", u.stroke},
                             {"requested", u.requested}, {"end", u.end}, {"speedUp", u.speedUp},
                             {"transitionCost", u.transitionCost}, {"fromRest", u.fromRest}, {"graphTransition", u.graphTransition}});
    if (!c.flags.has("json"))
      std::cout << u.function << ": unit " << u.unit << ", " << u.start << "–" << u.end << " s, stroke at " << u.stroke
                << " s (asked " << u.requested << "), transition cost " << u.transitionCost
                << (u.fromRest ? ", from rest" : "") << (u.graphTransition ? ", graph transition" : "") << "\n";
  }
  if (c.flags.has("json"))
    print({{"units", units}, {"cost", spliced->cost}, {"frames", qint64(spliced->clip.frameCount())},
           {"seconds", double(spliced->clip.duration())}});
  return kExitOk;
}

int runCheck(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("check", args, {}, "",
                        "Runs SQLite's integrity and foreign-key checks and the database's own: units inside their\n"
                        "clips and not overlapping, sync points inside their units, frame data of the right size,\n"
                        "transitions inside their clips. Exits 1 when a problem is found.",
                        c))
    return *done;
  auto db = Database::open(c.db);
  if (!db) return fail(c.name, db.error().message);
  auto report = db->check();
  if (!report) return fail(c.name, report.error().message);
  if (c.flags.has("json")) {
    QJsonArray problems;
    for (const auto& p : report->problems) problems.append(q(p));
    print({{"ok", report->problems.empty()}, {"problems", problems}, {"schema", db->schemaVersion()},
           {"clips", qint64(report->clips)}, {"units", qint64(report->units)}, {"annotations", qint64(report->annotations)},
           {"transitions", qint64(report->transitions)}});
  } else {
    for (const auto& p : report->problems) std::cout << c.db << ": " << p << "\n";
    if (report->problems.empty())
      std::cout << c.db << ": ok — schema " << db->schemaVersion() << ", " << report->clips << " clips, " << report->units
                << " units, " << report->annotations << " annotations, " << report->transitions << " transitions\n";
  }
  return report->problems.empty() ? kExitOk : kExitFailure;
}

}  // namespace

int runDb(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kDbHelp;
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  const std::string& command = args[0];
  if (command == "init") return runInit(rest);
  if (command == "import") return runImport(rest);
  if (command == "segment") return runSegment(rest);
  if (command == "annotate") return runAnnotate(rest);
  if (command == "list") return runList(rest);
  if (command == "query") return runQuery(rest);
  if (command == "build-graph") return runBuildGraph(rest);
  if (command == "splice") return runSplice(rest);
  if (command == "check") return runCheck(rest);
  std::cerr << "avatara db: unknown command '" << command << "' (see avatara db --help)\n";
  return kExitUsage;
}

}  // namespace avatara::cli
