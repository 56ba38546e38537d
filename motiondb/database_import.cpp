#include "motiondb/database.h"

#include "motiondb/clip_codec.h"
#include "motiondb/pose_features.h"
#include "motiondb/database_support.h"

namespace avatara::motiondb {

using namespace detail;
namespace fs = std::filesystem;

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
  DB_PREPARE(insert, "INSERT INTO clips (skeleton_id, name, source, content_hash, frame_rate, frame_count, frames, frames_checksum) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  insert.bind(1, skeletonId_).bind(2, in.name).bind(3, in.source).bind(4, in.contentHash);
  insert.bind(5, double(framesPerSecond_)).bind(6, (long long)in.clip.frameCount()).bind(7, frames).bind(8, frameChecksum(frames));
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

Status Database::completeDerivedData() {
  {
    DB_PREPARE(missing, "SELECT id, frames FROM clips WHERE frames_checksum = ''");
    DB_PREPARE(update, "UPDATE clips SET frames_checksum = ?2 WHERE id = ?1");
    for (;;) {
      AVATARA_TRY(row, missing.step());
      if (!row) break;
      update.bind(1, missing.integer(0)).bind(2, frameChecksum(missing.blob(1)));
      AVATARA_CHECK(wrap(db_, update.run()));
    }
  }
  DB_PREPARE(featureless, "SELECT c.id FROM clips c WHERE NOT EXISTS (SELECT 1 FROM features f WHERE f.clip_id = c.id)");
  std::vector<long long> clips;
  for (;;) {
    AVATARA_TRY(row, featureless.step());
    if (!row) break;
    clips.push_back(featureless.integer(0));
  }
  DB_PREPARE(feature, "INSERT INTO features (clip_id, dimensions, data) VALUES (?1, ?2, ?3)");
  for (long long clip : clips) {
    AVATARA_TRY(motion, clipMotion(clip));
    const std::vector<float> features = poseFeatures(skeleton_, motion);
    feature.bind(1, clip).bind(2, (long long)kFeatureDimensions).bind(3, bytesOf(features));
    AVATARA_CHECK(wrap(db_, feature.run()));
  }
  return success();
}

}  // namespace avatara::motiondb
