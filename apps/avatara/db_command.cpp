// avatara db: build and inspect a motion database — init, import, segment, annotate, list,
// query, build-graph, splice, check, export-eaf, import-eaf. Every command takes the database file first and --json
// for programs; imports and graph builds report progress on stderr.
#include <iostream>

#include <QJsonArray>
#include <QJsonObject>

#include "apps/avatara/db_support.h"
#include "runtime/body/rig.h"

namespace avatara::cli {

namespace {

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
  export-eaf   a clip's annotations as an ELAN file (.eaf)
  import-eaf   a clip's units and annotations from an ELAN file

Run 'avatara db <command> --help' for a command's options.
)";

}  // namespace

namespace db {

namespace fs = std::filesystem;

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

}  // namespace db

int runDb(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kDbHelp;
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  const std::string& command = args[0];
  if (command == "init") return db::runInit(rest);
  if (command == "import") return db::runImport(rest);
  if (command == "segment") return db::runSegment(rest);
  if (command == "annotate") return db::runAnnotate(rest);
  if (command == "list") return db::runList(rest);
  if (command == "query") return db::runQuery(rest);
  if (command == "build-graph") return db::runBuildGraph(rest);
  if (command == "splice") return db::runSplice(rest);
  if (command == "check") return db::runCheck(rest);
  if (command == "export-eaf") return db::runExportEaf(rest);
  if (command == "import-eaf") return db::runImportEaf(rest);
  std::cerr << "avatara db: unknown command '" << command << "' (see avatara db --help)\n";
  return kExitUsage;
}

}  // namespace avatara::cli
