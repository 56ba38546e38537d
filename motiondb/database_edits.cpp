#include "motiondb/database.h"

#include <algorithm>

#include "motiondb/database_support.h"

namespace avatara::motiondb {

using namespace detail;
namespace fs = std::filesystem;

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
      DB_PREPARE(put, "INSERT INTO phases (unit_id, sync_point, frame, estimated) VALUES (?1, ?2, ?3, 1)");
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
    // The points given are the annotator's; the others keep whether they were estimated.
    DB_PREPARE(put, "INSERT INTO phases (unit_id, sync_point, frame, estimated) VALUES (?1, ?2, ?3, 0) "
                    "ON CONFLICT (unit_id, sync_point) DO UPDATE SET frame = excluded.frame, estimated = 0");
    for (const auto& [name, seconds] : phases) {
      put.bind(1, unitId).bind(2, name).bind(3, double(merged.at(name)));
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
  DB_PREPARE(phases, "INSERT OR IGNORE INTO phases (unit_id, sync_point, frame, estimated) "
                     "SELECT ?1, sync_point, frame, estimated FROM phases WHERE unit_id = ?2");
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

Result<ClipUnits> Database::clipUnits(long long clip) const {
  AVATARA_TRY(frames, clipFrames(clip));
  (void)frames;  // only that the clip exists
  AVATARA_TRY(units, selectUnits(clip, std::nullopt, std::nullopt));
  return ClipUnits{clip, std::move(units)};
}

namespace {

std::string staleMessage(long long clip) {
  return "clip " + std::to_string(clip) +
         "'s units were changed by another program since they were read; nothing was written (look again, then redo the edit)";
}

}  // namespace

Result<ClipEdit> Database::editClip(long long clip, const std::function<Status()>& edit, const ClipUnits* expected) {
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  ClipEdit out;
  AVATARA_TRY(before, clipUnits(clip));
  if (expected && !(before == *expected)) return at(db_, staleMessage(clip));
  out.before = std::move(before);
  AVATARA_CHECK(edit());
  AVATARA_TRY(after, clipUnits(clip));
  out.after = std::move(after);
  AVATARA_CHECK(wrap(db_, tx->commit()));
  return out;
}

Status Database::replaceClipUnits(const ClipUnits& expected, const ClipUnits& next) {
  if (expected.clip != next.clip) return at(db_, "replaceClipUnits: two different clips");
  auto tx = Transaction::begin(db_);
  if (!tx) return at(db_, tx.error().message);
  AVATARA_TRY(current, clipUnits(next.clip));
  if (!(current == expected)) return at(db_, staleMessage(next.clip));
  AVATARA_TRY(frames, clipFrames(next.clip));
  DB_PREPARE(drop, "DELETE FROM units WHERE clip_id = ?1");  // annotations and phases cascade
  drop.bind(1, next.clip);
  AVATARA_CHECK(wrap(db_, drop.run()));
  DB_PREPARE(unitInsert, "INSERT INTO units (id, clip_id, first_frame, last_frame, kind) VALUES (?1, ?2, ?3, ?4, ?5)");
  DB_PREPARE(annotationInsert,
             "INSERT INTO annotations (id, unit_id, function_id, intensity, annotator, note, created_at) "
             "VALUES (?1, ?2, (SELECT id FROM functions WHERE name = ?3), ?4, ?5, ?6, "
             "coalesce(?7, strftime('%Y-%m-%dT%H:%M:%fZ', 'now')))");
  DB_PREPARE(phaseInsert, "INSERT INTO phases (unit_id, sync_point, frame, estimated) VALUES (?1, ?2, ?3, ?4)");
  DB_PREPARE(taken, "SELECT clip_id FROM units WHERE id = ?1");
  for (const UnitRow& u : next.units) {
    if (u.first >= u.last || u.last >= frames)
      return at(db_, "unit frames " + std::to_string(u.first) + ".." + std::to_string(u.last) + " do not lie in clip " +
                         std::to_string(next.clip) + " (frames 0.." + std::to_string(frames - 1) + ")");
    if (u.id != 0) {
      // Another program may have given the id to a unit of another clip meanwhile.
      taken.bind(1, u.id);
      AVATARA_TRY(clash, taken.step());
      taken.reset();
      if (clash) return at(db_, "unit id " + std::to_string(u.id) + " now belongs to another clip; nothing was written");
      unitInsert.bind(1, u.id);
    } else {
      unitInsert.bindNull(1);
    }
    unitInsert.bind(2, next.clip).bind(3, (long long)u.first).bind(4, (long long)u.last).bind(5, u.kind.empty() ? "segment" : u.kind);
    AVATARA_CHECK(wrap(db_, unitInsert.run()));
    const long long unitId = db_.lastInsertId();
    for (const AnnotationRow& a : u.annotations) {
      if (!(a.intensity >= 0.0f && a.intensity <= 1.0f)) return at(db_, "intensity must be within 0..1");
      if (a.id != 0) annotationInsert.bind(1, a.id);
      else annotationInsert.bindNull(1);
      annotationInsert.bind(2, unitId).bind(3, a.function).bind(4, double(a.intensity)).bind(5, a.annotator).bind(6, a.note);
      if (a.createdAt.empty()) annotationInsert.bindNull(7);
      else annotationInsert.bind(7, a.createdAt);
      if (auto done = annotationInsert.run(); !done) {
        return at(db_, "annotation '" + a.function + "' of unit " + std::to_string(unitId) + ": " + done.error().message +
                           " (is the function in the taxonomy, is the id free?)");
      }
    }
    float previous = -1.0f;
    for (const char* name : body::kSyncPoints) {
      auto it = u.phases.find(name);
      if (it == u.phases.end()) continue;
      if (it->second < float(u.first) - 1e-3f || it->second > float(u.last) + 1e-3f)
        return at(db_, std::string("sync point ") + name + " lies outside its unit's frames");
      if (it->second < previous - 1e-3f) return at(db_, std::string("sync point ") + name + " comes before an earlier one");
      previous = it->second;
    }
    for (const auto& [name, frame] : u.phases) {
      if (!isSyncPoint(name)) return at(db_, "'" + name + "' is not a BML sync point");
      phaseInsert.bind(1, unitId).bind(2, name).bind(3, double(frame)).bind(4, (long long)u.estimated.count(name));
      AVATARA_CHECK(wrap(db_, phaseInsert.run()));
    }
  }
  return wrap(db_, tx->commit());
}

}  // namespace avatara::motiondb
