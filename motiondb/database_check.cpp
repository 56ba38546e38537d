#include "motiondb/database.h"

#include "motiondb/clip_codec.h"
#include "motiondb/pose_features.h"
#include "motiondb/database_support.h"

namespace avatara::motiondb {

using namespace detail;
namespace fs = std::filesystem;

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
  AVATARA_CHECK(problem("SELECT 'unit ' || id FROM units WHERE first_frame < 0 OR last_frame <= first_frame",
                        "a unit's frames are out of order"));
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
  // Frame blobs decode to the frames they claim and are the bytes that were stored.
  DB_PREPARE(c, "SELECT id, frame_count, length(frames), frames, frames_checksum FROM clips");
  for (;;) {
    AVATARA_TRY(row, c.step());
    if (!row) break;
    ++report.clips;
    if (std::size_t(c.integer(2)) != std::size_t(c.integer(1)) * frameBytes(skeleton_))
      report.problems.push_back("clip " + std::to_string(c.integer(0)) + ": frame data does not match its frame count");
    else if (frameChecksum(c.blob(3)) != c.text(4))
      report.problems.push_back("clip " + std::to_string(c.integer(0)) + ": frame data is damaged (its checksum does not match)");
  }
  AVATARA_CHECK(problem("SELECT 'annotation ' || id FROM annotations WHERE NOT (intensity BETWEEN 0 AND 1)",
                        "an annotation's intensity is outside 0..1"));
  AVATARA_TRY(units, db_.scalar("SELECT count(*) FROM units"));
  AVATARA_TRY(annotations, db_.scalar("SELECT count(*) FROM annotations"));
  AVATARA_TRY(transitions, db_.scalar("SELECT count(*) FROM transitions"));
  report.units = std::size_t(units), report.annotations = std::size_t(annotations), report.transitions = std::size_t(transitions);
  return report;
}

}  // namespace avatara::motiondb
