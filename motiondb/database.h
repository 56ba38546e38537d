// The motion database (docs/motion-database.md): one SQLite file holding the skeleton every
// clip is stored on, the clips themselves, the units they are cut into, the communicative
// functions units are annotated with, their gesture phases, pose features and the transition
// graph. Every import and every edit is one transaction, so a crash leaves the old state or
// the new one; statements take their values only through bound parameters. One connection,
// its work in one file per concern: opening and queries (database.cpp), import
// (database_import.cpp), the unit edits an editor's undo commands call (database_edits.cpp),
// the transition graph (database_graph.cpp) and the integrity check (database_check.cpp).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "motiondb/segmentation.h"
#include "motiondb/sqlite.h"
#include "motiondb/transition_graph.h"
#include "runtime/body/clip.h"
#include "runtime/body/skeleton.h"
#include "runtime/core/result.h"

namespace avatara::motiondb {

using Progress = std::function<void(const std::string& stage, std::size_t done, std::size_t total)>;

struct ClipRow {
  long long id = 0;
  std::string name, source, contentHash, importedAt;
  std::size_t frames = 0;
};

struct AnnotationRow {
  long long id = 0;
  std::string function, annotator, note, createdAt;
  float intensity = 1.0f;
  friend bool operator==(const AnnotationRow&, const AnnotationRow&) = default;
};

struct UnitRow {
  long long id = 0, clip = 0;
  std::string clipName, kind;          // kind: segment, gesture or rest
  std::size_t first = 0, last = 0;     // clip frames, inclusive
  std::vector<AnnotationRow> annotations;
  std::map<std::string, float> phases; // sync point → clip frame
  std::set<std::string> estimated;      // sync points guessed from the motion, not yet accepted
  friend bool operator==(const UnitRow&, const UnitRow&) = default;
};

// All the annotation work on one clip: its units in order, each with its annotations and sync
// points. What an editor's undo puts back, and how it knows nobody else changed the clip.
struct ClipUnits {
  long long clip = 0;
  std::vector<UnitRow> units;
  friend bool operator==(const ClipUnits&, const ClipUnits&) = default;
};

struct ClipEdit {
  ClipUnits before, after;
};

struct FunctionRow {
  std::string name, gestureType, description;
  std::size_t units = 0;
};

// What an import stores: a clip already on the database's skeleton and at its frame rate.
struct NewClip {
  std::string name, source, contentHash;
  body::Clip clip;
  // An authored gesture comes annotated: it becomes one unit with this function and phases
  // (seconds from its start). Without it the clip is cut into units automatically.
  struct Annotation {
    std::string function;
    float intensity = 1.0f;
    std::map<std::string, float> phases;
  };
  std::optional<Annotation> annotation;
  SegmentationOptions segmentation;
};

struct ImportResult {
  long long clip = 0;
  bool alreadyPresent = false;
  std::size_t frames = 0;
  std::vector<long long> units;
};

struct CheckReport {
  std::vector<std::string> problems;  // empty: the database is sound
  std::size_t clips = 0, units = 0, annotations = 0, transitions = 0;
};

// A stored transition of the motion graph: from a frame of one clip to a frame of another (or
// the same), blended over `blend` frames with the target carried by `align` onto the source.
struct TransitionRow {
  long long id = 0, fromClip = 0, toClip = 0;
  std::string fromName, toName;
  std::size_t fromFrame = 0, toFrame = 0, blend = 0;
  float cost = 0.0f;
  motion::FloorTransform align;
};

struct GraphSummary {
  std::size_t frames = 0, candidates = 0, distances = 0, localMinima = 0, pruned = 0, transitions = 0;
};

class Database {
 public:
  // Makes a new database for clips on `skeleton`; the joint-maps file (its text is stored, so
  // the database stands alone) says how captured skeletons map onto it — none when the path is
  // empty. An existing file is refused.
  static Result<Database> create(const std::filesystem::path& file, const std::string& skeletonName,
                                 const body::Skeleton& skeleton, const std::filesystem::path& jointMaps,
                                 float framesPerSecond = 30.0f);
  // Opens a database of ours, migrating an older schema; a foreign or corrupt file is refused.
  static Result<Database> open(const std::filesystem::path& file);

  const std::filesystem::path& file() const { return db_.file(); }
  const Connection& connection() const { return db_; }
  int schemaVersion() const;
  int openedAtVersion() const { return openedAt_; }
  // Opened for reading only (a read-only file system or file): writes fail with SQLite's reason.
  bool readOnly() const { return readOnly_; }
  const body::Skeleton& skeleton() const { return skeleton_; }
  const std::string& skeletonName() const { return skeletonName_; }
  const std::string& jointMaps() const { return jointMaps_; }
  float framesPerSecond() const { return framesPerSecond_; }

  // A clip whose content hash is already stored is a no-op (alreadyPresent).
  Result<ImportResult> importClip(const NewClip& clip, const Progress& progress = {});

  Result<std::vector<ClipRow>> clips() const;
  Result<body::Clip> clipMotion(long long clip) const;
  // Units, optionally only those of one clip or annotated with one function.
  Result<std::vector<UnitRow>> units(std::optional<long long> clip = {}, std::optional<std::string> function = {}) const;
  Result<UnitRow> unit(long long id) const;
  Result<std::vector<FunctionRow>> functions() const;

  // Annotates a unit; sync points are seconds from the unit's first frame and replace those of
  // the same name (all of them must then be in order); a unit annotated without any gets them
  // estimated from its motion (estimatePhases). An unknown function is an error listing the
  // taxonomy.
  Result<long long> annotate(long long unit, const std::string& function, float intensity, const std::string& annotator,
                             const std::string& note, const std::map<std::string, float>& phases = {});
  Status addFunction(const std::string& name, const std::string& gestureType, const std::string& description);

  // Cuts a clip's units again; refused while some of them are annotated.
  Result<std::vector<long long>> segment(long long clip, const SegmentationOptions& options);
  // Splits a unit at a clip frame inside it: the unit keeps the first part (and its
  // annotations), a new one gets the rest.
  Result<long long> split(long long unit, std::size_t frame);
  // Merges a unit with the one that follows it in the same clip.
  Status merge(long long unit, long long next);
  // New first and last clip frames; sync points outside are dropped.
  Status trim(long long unit, std::size_t first, std::size_t last);

  // A clip's units as they are now.
  Result<ClipUnits> clipUnits(long long clip) const;
  // Runs `edit` (one or more of the edits above, on `clip`) in one transaction and returns the
  // clip's units before and after it. With `expected`, nothing is written unless the clip's
  // units are still exactly that: a program acting on a stale view (another program wrote to
  // the clip since it last read it) gets an error instead of merging blindly.
  Result<ClipEdit> editClip(long long clip, const std::function<Status()>& edit, const ClipUnits* expected = nullptr);
  // Puts `next` in place of a clip's units in one transaction, provided they are still
  // `expected` (else an error and nothing written): units, annotations (with their times) and
  // sync points keep the ids they had. An id of 0 is a new row.
  Status replaceClipUnits(const ClipUnits& expected, const ClipUnits& next);

  Result<GraphSummary> buildGraph(const GraphOptions& options, const Progress& progress = {});
  // The transitions leaving frames first..last of a clip and those arriving in them, cheapest
  // first: a unit's edges in the graph.
  Result<std::vector<TransitionRow>> transitionsTouching(long long clip, std::size_t first, std::size_t last) const;
  // A transition as it plays: `before` frames of its source up to the jump, the blend, then
  // `after` frames of its target, carried onto the source's floor position.
  Result<body::Clip> transitionMotion(const TransitionRow& transition, std::size_t before, std::size_t after) const;
  Result<CheckReport> check() const;

 private:
  explicit Database(Connection db) : db_(std::move(db)) {}
  Status load();
  // What a migrated database lacks: the checksums of its frame data, the features of its clips.
  Status completeDerivedData();
  Result<std::size_t> clipFrames(long long clip) const;
  Result<std::vector<UnitRow>> selectUnits(std::optional<long long> clip, std::optional<std::string> function,
                                           std::optional<long long> unit) const;
  // The edits without their transaction, for use inside a larger one.
  Result<long long> annotateIn(long long unit, const std::string& function, float intensity, const std::string& annotator,
                               const std::string& note, const std::map<std::string, float>& phases);
  Result<std::vector<long long>> insertUnits(long long clip, const std::vector<std::pair<std::size_t, std::size_t>>& ranges,
                                             const std::string& kind);

  Connection db_;
  int openedAt_ = 0;
  bool readOnly_ = false;
  long long skeletonId_ = 0;
  std::string skeletonName_, jointMaps_;
  body::Skeleton skeleton_;
  float framesPerSecond_ = 30.0f;
};

// A content hash of a file's bytes (XXH3, 128 bits, hex).
Result<std::string> hashFile(const std::filesystem::path& file);

}  // namespace avatara::motiondb
