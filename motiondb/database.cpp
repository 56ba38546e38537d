#include "motiondb/database.h"

#include "runtime/core/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include <xxhash.h>

#include "motiondb/clip_codec.h"
#include "motiondb/pose_features.h"
#include "motiondb/schema.h"
#include "runtime/body/keyframe_clip.h"

namespace avatara::motiondb {

namespace fs = std::filesystem;

namespace {

std::span<const std::byte> bytesOf(const std::vector<float>& v) {
  return {reinterpret_cast<const std::byte*>(v.data()), v.size() * sizeof(float)};
}

bool isSyncPoint(const std::string& name) {
  return std::any_of(std::begin(body::kSyncPoints), std::end(body::kSyncPoints), [&](const char* s) { return name == s; });
}

Error at(const Connection& db, const std::string& what) { return errorAt(db.file().string(), what); }

// Statements are prepared per call: edits are rare and small, and a prepared statement must
// not outlive a failed transaction's rollback anyway.
#define DB_PREPARE(var, sql)                                                  \
  auto var##_result = db_.prepare(sql);                                       \
  if (!var##_result) return at(db_, var##_result.error().message);            \
  Statement& var = var##_result.value()

Status wrap(const Connection& db, Status s) {
  if (!s) return at(db, s.error().message);
  return s;
}

}  // namespace

Result<std::string> hashFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return errorAt(file.string(), "cannot be read");
  XXH3_state_t* state = XXH3_createState();
  XXH3_128bits_reset(state);
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    XXH3_128bits_update(state, buffer.data(), std::size_t(in.gcount()));
  }
  const XXH128_hash_t h = XXH3_128bits_digest(state);
  XXH3_freeState(state);
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(h.high64), static_cast<unsigned long long>(h.low64));
  return std::string(hex);
}

Result<Database> Database::create(const fs::path& file, const std::string& skeletonName, const body::Skeleton& skeleton,
                                  const fs::path& jointMapsFile, float framesPerSecond) {
  std::error_code ec;
  if (fs::exists(file, ec)) return errorAt(file.string(), "already exists (avatara db init makes a new database)");
  std::string jointMaps = "<joint-maps version=\"1\"/>";
  if (!jointMapsFile.empty()) {
    std::ifstream in(jointMapsFile, std::ios::binary);
    std::ostringstream text;
    if (!in || !(text << in.rdbuf())) return errorAt(jointMapsFile.string(), "cannot be read (joint maps)");
    jointMaps = text.str();
  }
  // Built under a temporary name and renamed, so a failed init leaves no half-made database.
  AVATARA_TRY(reserved, AtomicFile::reserve(file));
  const fs::path partial = reserved.temporary();
  {
    AVATARA_TRY(db, Connection::open(partial, Connection::Mode::ReadWriteCreate));
    AVATARA_CHECK(wrap(db, db.execute("PRAGMA foreign_keys = ON")));
    AVATARA_TRY(tx, Transaction::begin(db));
    AVATARA_CHECK(wrap(db, createSchema(db)));
    AVATARA_TRY(insert, db.prepare("INSERT INTO skeletons (name, joint_count, joints, joint_maps) VALUES (?1, ?2, ?3, ?4)"));
    insert.bind(1, skeletonName).bind(2, (long long)skeleton.size()).bind(3, encodeSkeleton(skeleton)).bind(4, jointMaps);
    AVATARA_CHECK(wrap(db, insert.run()));
    AVATARA_TRY(rate, db.prepare("INSERT INTO settings (key, value) VALUES ('frame_rate', ?1)"));
    rate.bind(1, std::to_string(framesPerSecond));
    AVATARA_CHECK(wrap(db, rate.run()));
    AVATARA_CHECK(wrap(db, tx.commit()));
  }
  AVATARA_CHECK(reserved.commit());
  return open(file);
}

Result<Database> Database::open(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return errorAt(file.string(), "no such database (make one with: avatara db init)");
  if (!fs::is_regular_file(file, ec)) return errorAt(file.string(), "is not a file");
  AVATARA_TRY(connection, Connection::open(file, Connection::Mode::ReadWrite));
  Database db(std::move(connection));
  // Reading the header is the first thing that touches the file: a text file or a corrupt
  // one fails here with SQLite's "file is not a database".
  auto application = db.db_.scalar("PRAGMA application_id");
  if (!application) return errorAt(file.string(), "is not an Avatara motion database (" + application.error().message + ")");
  AVATARA_TRY(version, db.db_.scalar("PRAGMA user_version"));
  if (*application != kApplicationId)
    return errorAt(file.string(), "is an SQLite database but not an Avatara motion database (application_id " +
                                      std::to_string(*application) + ")");
  if (version > kSchemaVersion)
    return errorAt(file.string(), "has schema version " + std::to_string(version) + "; this Avatara reads up to " +
                                      std::to_string(kSchemaVersion));
  AVATARA_CHECK(wrap(db.db_, db.db_.execute("PRAGMA foreign_keys = ON")));
  // WAL: readers go on while one writer imports; a crash leaves the log to replay or drop.
  if (auto mode = db.db_.prepare("PRAGMA journal_mode = WAL")) (void)mode->run();
  db.openedAt_ = int(version);
  if (version < kSchemaVersion) {
    AVATARA_TRY(tx, Transaction::begin(db.db_));
    AVATARA_CHECK(wrap(db.db_, migrate(db.db_, int(version))));
    AVATARA_CHECK(wrap(db.db_, tx.commit()));
  }
  AVATARA_CHECK(db.load());
  return db;
}

Status Database::load() {
  DB_PREPARE(s, "SELECT id, name, joints, joint_maps FROM skeletons ORDER BY id LIMIT 1");
  AVATARA_TRY(row, s.step());
  if (!row) return at(db_, "holds no skeleton");
  skeletonId_ = s.integer(0);
  skeletonName_ = s.text(1);
  auto skeleton = decodeSkeleton(s.text(2));
  if (!skeleton) return at(db_, skeleton.error().message);
  skeleton_ = std::move(*skeleton);
  jointMaps_ = s.text(3);
  DB_PREPARE(rate, "SELECT value FROM settings WHERE key = 'frame_rate'");
  AVATARA_TRY(hasRate, rate.step());
  if (hasRate) framesPerSecond_ = float(std::atof(rate.text(0).c_str()));
  if (!(framesPerSecond_ > 0.0f && framesPerSecond_ <= 1000.0f)) return at(db_, "has no valid frame_rate setting");
  return success();
}

int Database::schemaVersion() const {
  auto v = db_.scalar("PRAGMA user_version");
  return v ? int(*v) : 0;
}

Result<ImportResult> Database::importClip(const NewClip& in, const Progress& progress) {
  if (in.clip.jointCount != skeleton_.size()) return at(db_, in.source + ": the clip is not on the database's skeleton");
  if (in.clip.frameCount() < 2) return at(db_, in.source + ": a clip needs at least two frames");
  ImportResult result;
  result.frames = in.clip.frameCount();
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  {
    DB_PREPARE(existing, "SELECT id FROM clips WHERE skeleton_id = ?1 AND content_hash = ?2");
    existing.bind(1, skeletonId_).bind(2, in.contentHash);
    AVATARA_TRY(found, existing.step());
    if (found) {
      result.clip = existing.integer(0);
      result.alreadyPresent = true;
      return result;  // the transaction rolls back: nothing was written
    }
  }
  if (progress) progress("writing " + in.name, 0, 3);
  const std::vector<std::byte> frames = encodeFrames(skeleton_, in.clip);
  DB_PREPARE(insert, "INSERT INTO clips (skeleton_id, name, source, content_hash, frame_rate, frame_count, frames) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  insert.bind(1, skeletonId_).bind(2, in.name).bind(3, in.source).bind(4, in.contentHash);
  insert.bind(5, double(framesPerSecond_)).bind(6, (long long)in.clip.frameCount()).bind(7, frames);
  AVATARA_CHECK(wrap(db_, insert.run()));
  result.clip = db_.lastInsertId();

  if (progress) progress("features of " + in.name, 1, 3);
  const std::vector<float> features = poseFeatures(skeleton_, in.clip);
  DB_PREPARE(feature, "INSERT INTO features (clip_id, dimensions, data) VALUES (?1, ?2, ?3)");
  feature.bind(1, result.clip).bind(2, (long long)kFeatureDimensions).bind(3, bytesOf(features));
  AVATARA_CHECK(wrap(db_, feature.run()));

  if (progress) progress("units of " + in.name, 2, 3);
  DB_PREPARE(unit, "INSERT INTO units (clip_id, first_frame, last_frame, kind) VALUES (?1, ?2, ?3, ?4)");
  const std::size_t last = in.clip.frameCount() - 1;
  if (in.annotation) {
    const bool rest = in.annotation->function == "rest";
    unit.bind(1, result.clip).bind(2, 0ll).bind(3, (long long)last).bind(4, rest ? "rest" : "gesture");
    AVATARA_CHECK(wrap(db_, unit.run()));
    result.units.push_back(db_.lastInsertId());
  } else {
    for (const auto& [first, end] : segmentAtLowSpeed(skeleton_, in.clip, in.segmentation)) {
      unit.bind(1, result.clip).bind(2, (long long)first).bind(3, (long long)end).bind(4, "segment");
      AVATARA_CHECK(wrap(db_, unit.run()));
      result.units.push_back(db_.lastInsertId());
    }
  }
  if (in.annotation) {
    // Sync points arrive in seconds from the clip's start.
    std::map<std::string, float> phases;
    for (const auto& [name, seconds] : in.annotation->phases) phases[name] = seconds;
    auto annotation = annotateIn(result.units.front(), in.annotation->function, in.annotation->intensity, "import", in.source, phases);
    if (!annotation) return Error{in.source + ": " + annotation.error().message};
  }
  AVATARA_CHECK(wrap(db_, tx->commit()));
  if (progress) progress("imported " + in.name, 3, 3);
  return result;
}

Result<std::vector<ClipRow>> Database::clips() const {
  DB_PREPARE(s, "SELECT id, name, source, content_hash, imported_at, frame_count FROM clips ORDER BY id");
  std::vector<ClipRow> out;
  for (;;) {
    AVATARA_TRY(row, s.step());
    if (!row) break;
    out.push_back({s.integer(0), s.text(1), s.text(2), s.text(3), s.text(4), std::size_t(s.integer(5))});
  }
  return out;
}

Result<std::size_t> Database::clipFrames(long long clip) const {
  DB_PREPARE(s, "SELECT frame_count FROM clips WHERE id = ?1");
  s.bind(1, clip);
  AVATARA_TRY(row, s.step());
  if (!row) return at(db_, "no clip " + std::to_string(clip));
  return std::size_t(s.integer(0));
}

Result<body::Clip> Database::clipMotion(long long clip) const {
  DB_PREPARE(s, "SELECT name, frame_count, frames FROM clips WHERE id = ?1");
  s.bind(1, clip);
  AVATARA_TRY(row, s.step());
  if (!row) return at(db_, "no clip " + std::to_string(clip));
  const std::vector<std::byte> blob = s.blob(2);
  auto motion = decodeFrames(skeleton_, blob, std::size_t(s.integer(1)), framesPerSecond_);
  if (!motion) return at(db_, "clip " + std::to_string(clip) + ": " + motion.error().message);
  motion->name = s.text(0);
  return motion;
}

Result<std::vector<UnitRow>> Database::units(std::optional<long long> clip, std::optional<std::string> function) const {
  return selectUnits(clip, function, std::nullopt);
}

Result<std::vector<UnitRow>> Database::selectUnits(std::optional<long long> clip, std::optional<std::string> function,
                                                   std::optional<long long> unit) const {
  // One filter for the units and for the annotations and sync points read with them.
  static const std::string filter =
      "(?1 IS NULL OR u.clip_id = ?1) AND (?3 IS NULL OR u.id = ?3) AND (?2 IS NULL OR EXISTS (SELECT 1 FROM annotations a "
      "JOIN functions f ON f.id = a.function_id WHERE a.unit_id = u.id AND f.name = ?2))";
  const auto bind = [&](Statement& statement) {
    if (clip) statement.bind(1, *clip);
    else statement.bindNull(1);
    if (function) statement.bind(2, *function);
    else statement.bindNull(2);
    if (unit) statement.bind(3, *unit);
    else statement.bindNull(3);
  };
  DB_PREPARE(s, "SELECT u.id, u.clip_id, c.name, u.kind, u.first_frame, u.last_frame FROM units u JOIN clips c ON c.id = u.clip_id "
                "WHERE " + filter + " ORDER BY u.clip_id, u.first_frame");
  bind(s);
  std::vector<UnitRow> out;
  std::map<long long, std::size_t> index;
  for (;;) {
    AVATARA_TRY(row, s.step());
    if (!row) break;
    UnitRow u;
    u.id = s.integer(0), u.clip = s.integer(1), u.clipName = s.text(2), u.kind = s.text(3);
    u.first = std::size_t(s.integer(4)), u.last = std::size_t(s.integer(5));
    index[u.id] = out.size();
    out.push_back(std::move(u));
  }
  DB_PREPARE(a, "SELECT a.unit_id, a.id, f.name, a.intensity, a.annotator, a.note, a.created_at FROM annotations a "
                "JOIN functions f ON f.id = a.function_id WHERE a.unit_id IN (SELECT u.id FROM units u WHERE " + filter + ") ORDER BY a.id");
  bind(a);
  for (;;) {
    AVATARA_TRY(row, a.step());
    if (!row) break;
    out[index.at(a.integer(0))].annotations.push_back({a.integer(1), a.text(2), a.text(4), a.text(5), a.text(6), float(a.real(3))});
  }
  DB_PREPARE(p, "SELECT p.unit_id, p.sync_point, p.frame FROM phases p WHERE p.unit_id IN (SELECT u.id FROM units u WHERE " + filter + ")");
  bind(p);
  for (;;) {
    AVATARA_TRY(row, p.step());
    if (!row) break;
    out[index.at(p.integer(0))].phases[p.text(1)] = float(p.real(2));
  }
  return out;
}

Result<UnitRow> Database::unit(long long id) const {
  AVATARA_TRY(found, selectUnits(std::nullopt, std::nullopt, id));
  if (found.empty()) return at(db_, "no unit " + std::to_string(id));
  return std::move(found.front());
}

Result<std::vector<FunctionRow>> Database::functions() const {
  DB_PREPARE(s, "SELECT f.name, ifnull(f.gesture_type, ''), f.description, "
                "(SELECT count(DISTINCT a.unit_id) FROM annotations a WHERE a.function_id = f.id) FROM functions f ORDER BY f.id");
  std::vector<FunctionRow> out;
  for (;;) {
    AVATARA_TRY(row, s.step());
    if (!row) break;
    out.push_back({s.text(0), s.text(1), s.text(2), std::size_t(s.integer(3))});
  }
  return out;
}

Result<long long> Database::annotateIn(long long unitId, const std::string& function, float intensity,
                                       const std::string& annotator, const std::string& note,
                                       const std::map<std::string, float>& phases) {
  if (!(intensity >= 0.0f && intensity <= 1.0f)) return at(db_, "intensity must be within 0..1");
  DB_PREPARE(u, "SELECT first_frame, last_frame FROM units WHERE id = ?1");
  u.bind(1, unitId);
  AVATARA_TRY(hasUnit, u.step());
  if (!hasUnit) return at(db_, "no unit " + std::to_string(unitId));
  const double first = double(u.integer(0)), last = double(u.integer(1));
  DB_PREPARE(f, "SELECT id FROM functions WHERE name = ?1");
  f.bind(1, function);
  AVATARA_TRY(hasFunction, f.step());
  if (!hasFunction) {
    std::string names;
    AVATARA_TRY(all, functions());
    for (const auto& row : all) names += (names.empty() ? "" : ", ") + row.name;
    return at(db_, "no function '" + function + "' in the taxonomy (it has: " + names + ")");
  }
  const long long functionId = f.integer(0);
  DB_PREPARE(insert, "INSERT INTO annotations (unit_id, function_id, intensity, annotator, note) VALUES (?1, ?2, ?3, ?4, ?5)");
  insert.bind(1, unitId).bind(2, functionId).bind(3, double(intensity)).bind(4, annotator).bind(5, note);
  AVATARA_CHECK(wrap(db_, insert.run()));
  const long long id = db_.lastInsertId();
  if (phases.empty()) {
    // A unit annotated without sync points for the first time gets them from its motion.
    DB_PREPARE(existing, "SELECT count(*), (SELECT clip_id FROM units WHERE id = ?1) FROM phases WHERE unit_id = ?1");
    existing.bind(1, unitId);
    AVATARA_TRY(row, existing.step());
    const bool none = row && existing.integer(0) == 0;
    const long long clip = row ? existing.integer(1) : 0;
    existing.reset();
    if (none) {
      AVATARA_TRY(motion, clipMotion(clip));
      DB_PREPARE(put, "INSERT INTO phases (unit_id, sync_point, frame) VALUES (?1, ?2, ?3)");
      for (const auto& [name, frame] : estimatePhases(skeleton_, motion, std::size_t(first), std::size_t(last))) {
        put.bind(1, unitId).bind(2, name).bind(3, double(frame));
        AVATARA_CHECK(wrap(db_, put.run()));
      }
    }
  } else {
    // Sync points in order, inside the unit.
    std::map<std::string, float> merged;
    {
      DB_PREPARE(old, "SELECT sync_point, frame FROM phases WHERE unit_id = ?1");
      old.bind(1, unitId);
      for (;;) {
        AVATARA_TRY(row, old.step());
        if (!row) break;
        merged[old.text(0)] = float(old.real(1));
      }
    }
    for (const auto& [name, seconds] : phases) {
      if (!isSyncPoint(name)) return at(db_, "'" + name + "' is not a BML sync point (start, ready, strokeStart, stroke, strokeEnd, relax, end)");
      const double frame = first + double(seconds) * framesPerSecond_;
      if (!(frame >= first - 1e-3 && frame <= last + 1e-3))
        return at(db_, "sync point " + name + " at " + std::to_string(seconds) + " s lies outside unit " + std::to_string(unitId) +
                           " (0.." + std::to_string((last - first) / framesPerSecond_) + " s)");
      merged[name] = float(std::clamp(frame, first, last));
    }
    float previous = -1.0f;
    for (const char* name : body::kSyncPoints) {
      auto it = merged.find(name);
      if (it == merged.end()) continue;
      if (it->second < previous - 1e-3f) return at(db_, std::string("sync point ") + name + " comes before an earlier one");
      previous = it->second;
    }
    DB_PREPARE(put, "INSERT OR REPLACE INTO phases (unit_id, sync_point, frame) VALUES (?1, ?2, ?3)");
    for (const auto& [name, frame] : merged) {
      put.bind(1, unitId).bind(2, name).bind(3, double(frame));
      AVATARA_CHECK(wrap(db_, put.run()));
    }
  }
  // An annotated segment is a gesture (or rest).
  DB_PREPARE(kind, "UPDATE units SET kind = ?2 WHERE id = ?1 AND kind = 'segment'");
  kind.bind(1, unitId).bind(2, function == "rest" ? "rest" : "gesture");
  AVATARA_CHECK(wrap(db_, kind.run()));
  return id;
}

Result<long long> Database::annotate(long long unit, const std::string& function, float intensity, const std::string& annotator,
                                     const std::string& note, const std::map<std::string, float>& phases) {
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  AVATARA_TRY(id, annotateIn(unit, function, intensity, annotator, note, phases));
  AVATARA_CHECK(wrap(db_, tx->commit()));
  return id;
}

Status Database::addFunction(const std::string& name, const std::string& gestureType, const std::string& description) {
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  DB_PREPARE(s, "INSERT INTO functions (name, gesture_type, description) VALUES (?1, ?2, ?3)");
  s.bind(1, name).bind(3, description);
  if (gestureType.empty()) s.bindNull(2);
  else s.bind(2, gestureType);
  AVATARA_CHECK(wrap(db_, s.run()));
  return wrap(db_, tx->commit());
}

Result<std::vector<long long>> Database::insertUnits(long long clip, const std::vector<std::pair<std::size_t, std::size_t>>& ranges,
                                                     const std::string& kind) {
  DB_PREPARE(s, "INSERT INTO units (clip_id, first_frame, last_frame, kind) VALUES (?1, ?2, ?3, ?4)");
  std::vector<long long> ids;
  for (const auto& [first, last] : ranges) {
    s.bind(1, clip).bind(2, (long long)first).bind(3, (long long)last).bind(4, kind);
    AVATARA_CHECK(wrap(db_, s.run()));
    ids.push_back(db_.lastInsertId());
  }
  return ids;
}

Result<std::vector<long long>> Database::segment(long long clip, const SegmentationOptions& options) {
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  DB_PREPARE(annotated, "SELECT count(*) FROM annotations a JOIN units u ON u.id = a.unit_id WHERE u.clip_id = ?1");
  annotated.bind(1, clip);
  AVATARA_TRY(row, annotated.step());
  if (row && annotated.integer(0) > 0)
    return at(db_, "clip " + std::to_string(clip) + " has annotated units; split, merge or trim them by hand instead");
  AVATARA_TRY(motion, clipMotion(clip));
  DB_PREPARE(drop, "DELETE FROM units WHERE clip_id = ?1");
  drop.bind(1, clip);
  AVATARA_CHECK(wrap(db_, drop.run()));
  AVATARA_TRY(ids, insertUnits(clip, segmentAtLowSpeed(skeleton_, motion, options), "segment"));
  AVATARA_CHECK(wrap(db_, tx->commit()));
  return ids;
}

Result<long long> Database::split(long long unitId, std::size_t frame) {
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  AVATARA_TRY(u, unit(unitId));
  if (frame <= u.first || frame >= u.last)
    return at(db_, "unit " + std::to_string(unitId) + " spans frames " + std::to_string(u.first) + ".." + std::to_string(u.last) +
                       "; split at a frame strictly inside");
  DB_PREPARE(shorten, "UPDATE units SET last_frame = ?2 WHERE id = ?1");
  shorten.bind(1, unitId).bind(2, (long long)frame);
  AVATARA_CHECK(wrap(db_, shorten.run()));
  AVATARA_TRY(ids, insertUnits(u.clip, {{frame, u.last}}, "segment"));
  // Sync points after the cut no longer belong to this unit.
  DB_PREPARE(drop, "DELETE FROM phases WHERE unit_id = ?1 AND frame > ?2");
  drop.bind(1, unitId).bind(2, double(frame));
  AVATARA_CHECK(wrap(db_, drop.run()));
  AVATARA_CHECK(wrap(db_, tx->commit()));
  return ids.front();
}

Status Database::merge(long long unitId, long long nextId) {
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  AVATARA_TRY(a, unit(unitId));
  AVATARA_TRY(b, unit(nextId));
  if (a.clip != b.clip || b.first != a.last)
    return at(db_, "units " + std::to_string(unitId) + " and " + std::to_string(nextId) +
                       " are not neighbours in one clip (the second must start where the first ends)");
  DB_PREPARE(grow, "UPDATE units SET last_frame = ?2 WHERE id = ?1");
  grow.bind(1, unitId).bind(2, (long long)b.last);
  AVATARA_CHECK(wrap(db_, grow.run()));
  // The second unit's annotations come along; its sync points too, where the first has none.
  DB_PREPARE(move, "UPDATE annotations SET unit_id = ?1 WHERE unit_id = ?2");
  move.bind(1, unitId).bind(2, nextId);
  AVATARA_CHECK(wrap(db_, move.run()));
  DB_PREPARE(phases, "INSERT OR IGNORE INTO phases (unit_id, sync_point, frame) SELECT ?1, sync_point, frame FROM phases WHERE unit_id = ?2");
  phases.bind(1, unitId).bind(2, nextId);
  AVATARA_CHECK(wrap(db_, phases.run()));
  DB_PREPARE(drop, "DELETE FROM units WHERE id = ?1");
  drop.bind(1, nextId);
  AVATARA_CHECK(wrap(db_, drop.run()));
  return wrap(db_, tx->commit());
}

Status Database::trim(long long unitId, std::size_t first, std::size_t last) {
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  AVATARA_TRY(u, unit(unitId));
  AVATARA_TRY(frames, clipFrames(u.clip));
  if (first >= last || last >= frames)
    return at(db_, "trim needs first < last within the clip's frames 0.." + std::to_string(frames - 1));
  DB_PREPARE(s, "UPDATE units SET first_frame = ?2, last_frame = ?3 WHERE id = ?1");
  s.bind(1, unitId).bind(2, (long long)first).bind(3, (long long)last);
  AVATARA_CHECK(wrap(db_, s.run()));
  DB_PREPARE(drop, "DELETE FROM phases WHERE unit_id = ?1 AND (frame < ?2 OR frame > ?3)");
  drop.bind(1, unitId).bind(2, double(first)).bind(3, double(last));
  AVATARA_CHECK(wrap(db_, drop.run()));
  return wrap(db_, tx->commit());
}

Result<GraphSummary> Database::buildGraph(const GraphOptions& options, const Progress& progress) {
  AVATARA_TRY(rows, clips());
  std::vector<body::Clip> motions;
  std::vector<std::vector<float>> features;
  motions.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (progress) progress("reading clips", i, rows.size());
    AVATARA_TRY(m, clipMotion(rows[i].id));
    motions.push_back(std::move(m));
    DB_PREPARE(f, "SELECT data FROM features WHERE clip_id = ?1");
    f.bind(1, rows[i].id);
    AVATARA_TRY(row, f.step());
    std::vector<float> v;
    if (row) {
      const std::vector<std::byte> blob = f.blob(0);
      v.resize(blob.size() / sizeof(float));
      std::memcpy(v.data(), blob.data(), v.size() * sizeof(float));
    }
    if (v.size() != motions.back().frameCount() * kFeatureDimensions) v = poseFeatures(skeleton_, motions.back());
    features.push_back(std::move(v));
  }
  std::vector<GraphClip> input;
  for (std::size_t i = 0; i < rows.size(); ++i) input.push_back({&motions[i], features[i]});
  const GraphReport report = buildTransitionGraph(skeleton_, input, options, [&](std::size_t done, std::size_t total) {
    if (progress) progress("searching transitions", done, total);
  });

  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  AVATARA_CHECK(wrap(db_, db_.execute("DELETE FROM transitions")));
  DB_PREPARE(s, "INSERT INTO transitions (from_clip, from_frame, to_clip, to_frame, blend, cost, align_theta, align_x, align_z) "
                "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  for (const GraphTransition& t : report.transitions) {
    s.bind(1, rows[t.fromClip].id).bind(2, (long long)t.fromFrame).bind(3, rows[t.toClip].id).bind(4, (long long)t.toFrame);
    s.bind(5, (long long)options.window).bind(6, double(t.cost)).bind(7, double(t.align.theta));
    s.bind(8, double(t.align.x)).bind(9, double(t.align.z));
    AVATARA_CHECK(wrap(db_, s.run()));
  }
  DB_PREPARE(setting, "INSERT OR REPLACE INTO settings (key, value) VALUES (?1, ?2)");
  setting.bind(1, "graph_window").bind(2, std::to_string(options.window));
  AVATARA_CHECK(wrap(db_, setting.run()));
  setting.bind(1, "graph_threshold").bind(2, std::to_string(options.threshold));
  AVATARA_CHECK(wrap(db_, setting.run()));
  AVATARA_CHECK(wrap(db_, tx->commit()));
  GraphSummary out;
  out.frames = report.frames, out.candidates = report.candidates, out.distances = report.distances;
  out.localMinima = report.localMinima, out.pruned = report.pruned, out.transitions = report.transitions.size();
  return out;
}

Result<CheckReport> Database::check() const {
  CheckReport report;
  {
    DB_PREPARE(s, "PRAGMA integrity_check");
    for (;;) {
      AVATARA_TRY(row, s.step());
      if (!row) break;
      if (s.text(0) != "ok") report.problems.push_back("integrity: " + s.text(0));
    }
  }
  {
    DB_PREPARE(s, "PRAGMA foreign_key_check");
    for (;;) {
      AVATARA_TRY(row, s.step());
      if (!row) break;
      report.problems.push_back("foreign key: row " + std::to_string(s.integer(1)) + " of " + s.text(0) + " refers to a missing " + s.text(2));
    }
  }
  if (!report.problems.empty()) return report;  // the rest would read broken rows
  // Our own invariants.
  const auto problem = [&](const std::string& sql, const std::string& what) -> Status {
    DB_PREPARE(s, sql);
    for (;;) {
      AVATARA_TRY(row, s.step());
      if (!row) break;
      report.problems.push_back(what + " (" + s.text(0) + ")");
    }
    return success();
  };
  AVATARA_CHECK(problem("SELECT 'unit ' || u.id FROM units u JOIN clips c ON c.id = u.clip_id WHERE u.last_frame >= c.frame_count",
                        "a unit ends beyond its clip"));
  AVATARA_CHECK(problem("SELECT 'clip ' || c.id FROM clips c WHERE NOT EXISTS (SELECT 1 FROM units u WHERE u.clip_id = c.id)",
                        "a clip has no units"));
  AVATARA_CHECK(problem("SELECT 'clip ' || c.id FROM clips c WHERE NOT EXISTS (SELECT 1 FROM features f WHERE f.clip_id = c.id)",
                        "a clip has no features"));
  AVATARA_CHECK(problem("SELECT 'unit ' || p.unit_id || ' ' || p.sync_point FROM phases p JOIN units u ON u.id = p.unit_id "
                        "WHERE p.frame < u.first_frame OR p.frame > u.last_frame",
                        "a sync point lies outside its unit"));
  AVATARA_CHECK(problem("SELECT 'units ' || a.id || ' and ' || b.id FROM units a JOIN units b ON a.clip_id = b.clip_id AND a.id < b.id "
                        "WHERE a.first_frame < b.last_frame AND b.first_frame < a.last_frame",
                        "two units of a clip overlap"));
  AVATARA_CHECK(problem("SELECT 'transition ' || t.id FROM transitions t JOIN clips a ON a.id = t.from_clip JOIN clips b ON b.id = t.to_clip "
                        "WHERE t.from_frame + t.blend > a.frame_count OR t.to_frame + t.blend > b.frame_count",
                        "a transition's blend runs past its clip"));
  // Frame blobs decode to the frames they claim.
  DB_PREPARE(c, "SELECT id, frame_count, length(frames) FROM clips");
  for (;;) {
    AVATARA_TRY(row, c.step());
    if (!row) break;
    ++report.clips;
    if (std::size_t(c.integer(2)) != std::size_t(c.integer(1)) * frameBytes(skeleton_))
      report.problems.push_back("clip " + std::to_string(c.integer(0)) + ": frame data does not match its frame count");
  }
  AVATARA_TRY(units, db_.scalar("SELECT count(*) FROM units"));
  AVATARA_TRY(annotations, db_.scalar("SELECT count(*) FROM annotations"));
  AVATARA_TRY(transitions, db_.scalar("SELECT count(*) FROM transitions"));
  report.units = std::size_t(units), report.annotations = std::size_t(annotations), report.transitions = std::size_t(transitions);
  return report;
}

}  // namespace avatara::motiondb
