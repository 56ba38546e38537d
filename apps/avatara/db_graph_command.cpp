// avatara db build-graph, splice: transitions between units, and units spliced for requests.
#include <iostream>

#include "runtime/core/limits.h"

#include <QJsonArray>
#include <QJsonObject>

#include "apps/avatara/db_support.h"
#include "motiondb/database_unit_library.h"
#include "runtime/body/bvh.h"
#include "runtime/motion/splicer.h"

namespace avatara::cli::db {

namespace fs = std::filesystem;

namespace {

const std::vector<FlagSpec> kGraphFlags = {
    {"window", "K", "frames compared and blended over (default 10)"},
    {"threshold", "M", "largest point-cloud distance of a transition, metres rms (default 0.05)"},
    {"neighbours", "N", "candidates examined per frame (default 12)"},
};

const std::vector<FlagSpec> kSpliceFlags = {
    {"request", "FUNCTION@SECONDS[:INTENSITY]", "a gesture whose stroke lands at that time (repeatable)"},
    {"duration", "S", "the motion lasts at least this long"},
    {"out", "FILE.bvh", "write the spliced motion as BVH"},
};

}  // namespace

int runBuildGraph(const std::vector<std::string>& args) {
  Command c;
  if (auto done = parse("build-graph", args, kGraphFlags, "[--window K] [--threshold M] [--neighbours N]",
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
  if (auto done = parse("splice", args, kSpliceFlags, "--request greeting@0.5 [--request offer@2.0 ...] [--out seq.bvh]",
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
        stroke < 0 || stroke > limits::kMaxPerformanceSeconds || (colon != std::string::npos && (!parseNumber(r.substr(colon + 1), intensity) || intensity < 0 || intensity > 1)))
      return usageError(c.name, "--request takes FUNCTION@SECONDS[:INTENSITY], e.g. greeting@0.5, seconds 0 to " +
                                    std::to_string(int(limits::kMaxPerformanceSeconds)) + " and intensity 0 to 1, not '" + r + "'");
    g.function = r.substr(0, at), g.stroke = stroke, g.intensity = float(intensity);
    requests.push_back(g);
  }
  motion::SpliceOptions options;
  double duration = 0;
  if (!numberFlag(c.flags, "duration", 0, limits::kMaxPerformanceSeconds, duration))
    return usageError(c.name, "--duration must be 0 to " + std::to_string(int(limits::kMaxPerformanceSeconds)) + " seconds");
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

}  // namespace avatara::cli::db
