#include "motiondb/database.h"

#include <unistd.h>

#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/core/mounted_files.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <xxhash.h>

#include "motiondb/clip_codec.h"
#include "motiondb/schema.h"
#include "runtime/core/xml_text.h"
#include "runtime/core/atomic_file.h"
#include "motiondb/database_support.h"

namespace avatara::motiondb {

using namespace detail;
namespace fs = std::filesystem;

Result<std::string> hashFile(const fs::path& file) {
  AVATARA_TRY(bytes, readFileBounded(file, limits::kMaxMotionBytes, "a clip"));
  XXH3_state_t* state = XXH3_createState();
  XXH3_128bits_reset(state);
  XXH3_128bits_update(state, bytes.data(), bytes.size());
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
    AVATARA_TRY(text, readFileBounded(jointMapsFile, limits::kMaxDescriptionBytes, "joint maps"));
    jointMaps = std::move(text);
  }
  // Built under a temporary name and renamed, so a failed init leaves no half-made database.
  AVATARA_TRY(reserved, AtomicFile::reserve(file));
  const fs::path partial = reserved.temporary();
  // SQLite's own files beside the temporary go with it, whatever happens.
  struct Sidecars {
    fs::path base;
    ~Sidecars() {
      std::error_code ignored;
      for (const char* suffix : {"-journal", "-wal", "-shm"}) fs::remove(base.string() + suffix, ignored);
    }
  } sidecars{partial};
  const auto build = [&]() -> Status {
    AVATARA_TRY(db, Connection::open(partial, Connection::Mode::ReadWriteCreate));
    AVATARA_CHECK(db.execute("PRAGMA foreign_keys = ON"));
    AVATARA_TRY(tx, Transaction::begin(db));
    AVATARA_CHECK(createSchema(db));
    AVATARA_TRY(insert, db.prepare("INSERT INTO skeletons (name, joint_count, joints, joint_maps) VALUES (?1, ?2, ?3, ?4)"));
    insert.bind(1, skeletonName).bind(2, (long long)skeleton.size()).bind(3, encodeSkeleton(skeleton)).bind(4, jointMaps);
    AVATARA_CHECK(insert.run());
    AVATARA_TRY(rate, db.prepare("INSERT INTO settings (key, value) VALUES ('frame_rate', ?1)"));
    rate.bind(1, std::to_string(framesPerSecond));
    AVATARA_CHECK(rate.run());
    return tx.commit();
  };
  // Errors name the database asked for, not the temporary it is built under.
  if (Status built = build(); !built) {
    std::string message = built.error().message;
    if (const std::string prefix = partial.string() + ": "; message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
    return errorAt(file.string(), message);
  }
  AVATARA_CHECK(reserved.commit());
  return open(file);
}

Result<Database> Database::open(const fs::path& file) {
  std::error_code ec;
  // A database inside an .avatara package is read from the package's copy, read-only.
  bool inPackage = false;
  if (auto image = readMountedFile(file, &inPackage)) {
    AVATARA_TRY(connection, Connection::openImage(*image, file));
    Database db(std::move(connection));
    auto application = db.db_.scalar("PRAGMA application_id");
    if (!application || *application != kApplicationId) return errorAt(file.string(), "is not an Avatara motion database");
    AVATARA_TRY(version, db.db_.scalar("PRAGMA user_version"));
    if (version != kSchemaVersion)
      return errorAt(file.string(), "has schema version " + std::to_string(version) + "; a packaged database is read as it is, at version " +
                                        std::to_string(kSchemaVersion) + " (unpack it and open it to upgrade it)");
    db.openedAt_ = int(version);
    db.readOnly_ = true;
    AVATARA_CHECK(db.load());
    return db;
  }
  if (inPackage) return errorAt(file.string(), "is not in the package");
  if (!fs::exists(file, ec)) return errorAt(file.string(), "no such database (make one with: avatara db init)");
  if (!fs::is_regular_file(file, ec)) return errorAt(file.string(), "is not a file");
  // A database others may only read (a read-only file system, a file without write
  // permission) is opened for reading: every query works, writes fail with SQLite's reason.
  const fs::path folder = fs::absolute(file, ec).parent_path();
  const bool folderWritable = ::access(folder.c_str(), W_OK) == 0;
  const bool fileWritable = ::access(file.c_str(), W_OK) == 0;
  const Connection::Mode mode = !folderWritable && !fileWritable ? Connection::Mode::Immutable
                                : !fileWritable                  ? Connection::Mode::ReadOnly
                                : !folderWritable                ? Connection::Mode::Immutable
                                                                 : Connection::Mode::ReadWrite;
  AVATARA_TRY(connection, Connection::open(file, mode));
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
  db.openedAt_ = int(version);
  db.readOnly_ = mode != Connection::Mode::ReadWrite;
  if (db.readOnly_) {
    if (version < kSchemaVersion)
      return errorAt(file.string(), "has schema version " + std::to_string(version) + " and needs upgrading to " +
                                        std::to_string(kSchemaVersion) + ", but it can only be read here (" +
                                        (folderWritable ? "the file is read-only" : "its folder is read-only") + ")");
    AVATARA_CHECK(db.load());
    return db;
  }
  // WAL: readers go on while one writer imports; a crash leaves the log to replay or drop.
  if (auto journal = db.db_.prepare("PRAGMA journal_mode = WAL")) (void)journal->run();
  if (version < kSchemaVersion) {
    // The schema and what older versions did not store (features before 2, checksums before
    // 4) in one transaction: a kill leaves the old database or the whole new one.
    AVATARA_TRY(tx, Transaction::begin(db.db_));
    AVATARA_CHECK(wrap(db.db_, migrate(db.db_, int(version))));
    AVATARA_CHECK(db.load());
    AVATARA_CHECK(db.completeDerivedData());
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
  DB_PREPARE(s, "SELECT name, frame_count, frames, frames_checksum FROM clips WHERE id = ?1");
  s.bind(1, clip);
  AVATARA_TRY(row, s.step());
  if (!row) return at(db_, "no clip " + std::to_string(clip));
  const std::vector<std::byte> blob = s.blob(2);
  if (frameChecksum(blob) != s.text(3))
    return at(db_, "clip " + std::to_string(clip) + " (" + s.text(0) +
                       "): its frame data is damaged (the checksum does not match; import the clip again)");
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
  DB_PREPARE(s, "SELECT u.id, u.clip_id, c.name, u.kind, u.first_frame, u.last_frame, c.frame_count FROM units u "
                "JOIN clips c ON c.id = u.clip_id WHERE " + filter + " ORDER BY u.clip_id, u.first_frame");
  // Rows are read as if from a file someone else wrote: a value no edit of ours makes (a
  // frame past the clip, an intensity of 1e308) is refused here, before anything uses it.
  const auto damaged = [&](long long id, const std::string& what) {
    return at(db_, "unit " + std::to_string(id) + " " + what + " (the database is damaged; see avatara db check)");
  };
  bind(s);
  std::vector<UnitRow> out;
  std::map<long long, std::size_t> index;
  for (;;) {
    AVATARA_TRY(row, s.step());
    if (!row) break;
    UnitRow u;
    u.id = s.integer(0), u.clip = s.integer(1), u.clipName = s.text(2), u.kind = s.text(3);
    const long long first = s.integer(4), last = s.integer(5), frames = s.integer(6);
    if (first < 0 || last <= first || last >= frames)
      return damaged(u.id, "has frames " + std::to_string(first) + "–" + std::to_string(last) + " in a clip of " + std::to_string(frames));
    u.first = std::size_t(first), u.last = std::size_t(last);
    index[u.id] = out.size();
    out.push_back(std::move(u));
  }
  DB_PREPARE(a, "SELECT a.unit_id, a.id, f.name, a.intensity, a.annotator, a.note, a.created_at FROM annotations a "
                "JOIN functions f ON f.id = a.function_id WHERE a.unit_id IN (SELECT u.id FROM units u WHERE " + filter + ") ORDER BY a.id");
  bind(a);
  for (;;) {
    AVATARA_TRY(row, a.step());
    if (!row) break;
    const auto found = index.find(a.integer(0));
    if (found == index.end()) return damaged(a.integer(0), "is annotated but has no clip");
    const double intensity = a.real(3);
    if (!(intensity >= 0.0 && intensity <= 1.0)) return damaged(a.integer(0), "has an annotation of intensity " + xml_text::number(intensity));
    out[found->second].annotations.push_back({a.integer(1), a.text(2), a.text(4), a.text(5), a.text(6), float(intensity)});
  }
  DB_PREPARE(p, "SELECT p.unit_id, p.sync_point, p.frame, p.estimated FROM phases p WHERE p.unit_id IN (SELECT u.id FROM units u WHERE " + filter + ")");
  bind(p);
  for (;;) {
    AVATARA_TRY(row, p.step());
    if (!row) break;
    const auto found = index.find(p.integer(0));
    if (found == index.end()) return damaged(p.integer(0), "has sync points but no clip");
    UnitRow& u = out[found->second];
    const double frame = p.real(2);
    if (!(frame >= double(u.first) && frame <= double(u.last)))
      return damaged(u.id, "has its " + p.text(1) + " at frame " + xml_text::number(frame) + ", outside the unit");
    u.phases[p.text(1)] = float(frame);
    if (p.integer(3)) u.estimated.insert(p.text(1));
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

}  // namespace avatara::motiondb
