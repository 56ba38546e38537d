#include "motiondb/schema.h"

#include <string>

namespace avatara::motiondb {

// Version 1: skeletons, clips, units, the function taxonomy, annotations and phases.
const char* const kSchemaVersion1 = R"SQL(
CREATE TABLE settings (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE skeletons (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL UNIQUE,
  joint_count INTEGER NOT NULL CHECK (joint_count > 0),
  joints      TEXT NOT NULL,   -- one joint per line: name parent offset(3) rest-rotation(wxyz) end
  joint_maps  TEXT NOT NULL    -- the joint-maps XML captured skeletons are retargeted with
);
CREATE TABLE clips (
  id           INTEGER PRIMARY KEY,
  skeleton_id  INTEGER NOT NULL REFERENCES skeletons(id) ON DELETE CASCADE,
  name         TEXT NOT NULL,
  source       TEXT NOT NULL,
  content_hash TEXT NOT NULL,
  frame_rate   REAL NOT NULL CHECK (frame_rate > 0),
  frame_count  INTEGER NOT NULL CHECK (frame_count > 0),
  frames       BLOB NOT NULL,
  imported_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')),
  UNIQUE (skeleton_id, content_hash)
);
CREATE TABLE units (
  id          INTEGER PRIMARY KEY,
  clip_id     INTEGER NOT NULL REFERENCES clips(id) ON DELETE CASCADE,
  first_frame INTEGER NOT NULL CHECK (first_frame >= 0),
  last_frame  INTEGER NOT NULL,
  kind        TEXT NOT NULL CHECK (kind IN ('segment', 'gesture', 'rest')),
  CHECK (last_frame > first_frame)
);
CREATE INDEX units_by_clip ON units(clip_id, first_frame);
CREATE TABLE functions (
  id           INTEGER PRIMARY KEY,
  name         TEXT NOT NULL UNIQUE,
  gesture_type TEXT CHECK (gesture_type IN ('beat', 'deictic', 'iconic', 'metaphoric', 'emblem')),
  description  TEXT NOT NULL DEFAULT ''
);
CREATE TABLE annotations (
  id          INTEGER PRIMARY KEY,
  unit_id     INTEGER NOT NULL REFERENCES units(id) ON DELETE CASCADE,
  function_id INTEGER NOT NULL REFERENCES functions(id),
  intensity   REAL NOT NULL DEFAULT 1 CHECK (intensity BETWEEN 0 AND 1),
  annotator   TEXT NOT NULL DEFAULT '',
  note        TEXT NOT NULL DEFAULT '',
  created_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE INDEX annotations_by_function ON annotations(function_id);
CREATE INDEX annotations_by_unit ON annotations(unit_id);
CREATE TABLE phases (
  unit_id    INTEGER NOT NULL REFERENCES units(id) ON DELETE CASCADE,
  sync_point TEXT NOT NULL CHECK (sync_point IN ('start', 'ready', 'strokeStart', 'stroke', 'strokeEnd', 'relax', 'end')),
  frame      REAL NOT NULL,   -- in the clip's frames, so splitting and trimming keep it
  PRIMARY KEY (unit_id, sync_point)
);
)SQL";

namespace {

// Version 2: pose features for the candidate search and the transition graph.
const char* const kMigrationTo2 = R"SQL(
CREATE TABLE features (
  clip_id    INTEGER PRIMARY KEY REFERENCES clips(id) ON DELETE CASCADE,
  dimensions INTEGER NOT NULL CHECK (dimensions > 0),
  data       BLOB NOT NULL     -- frame-major float32
);
CREATE TABLE transitions (
  id          INTEGER PRIMARY KEY,
  from_clip   INTEGER NOT NULL REFERENCES clips(id) ON DELETE CASCADE,
  from_frame  INTEGER NOT NULL,
  to_clip     INTEGER NOT NULL REFERENCES clips(id) ON DELETE CASCADE,
  to_frame    INTEGER NOT NULL,
  blend       INTEGER NOT NULL CHECK (blend > 0),  -- frames blended over
  cost        REAL NOT NULL,
  align_theta REAL NOT NULL,
  align_x     REAL NOT NULL,
  align_z     REAL NOT NULL
);
CREATE INDEX transitions_by_source ON transitions(from_clip, from_frame);
)SQL";

// Version 3: a sync point the database estimated from the motion is marked so, until an
// annotator accepts or moves it (the editor shows it as a ghost).
const char* const kMigrationTo3 = R"SQL(
ALTER TABLE phases ADD COLUMN estimated INTEGER NOT NULL DEFAULT 0 CHECK (estimated IN (0, 1));
)SQL";

// Version 4: a checksum of each clip's frame data, so damage inside the blob (which SQLite's
// integrity check cannot see) is found by check and refused by readers. Filled in by
// Database::open for clips stored before it.
const char* const kMigrationTo4 = R"SQL(
ALTER TABLE clips ADD COLUMN frames_checksum TEXT NOT NULL DEFAULT '';
)SQL";

struct Seed {
  const char* name;
  const char* type;  // null: not a gesture type
  const char* description;
};

constexpr Seed kFunctions[] = {
    {"greeting", "emblem", "hello: a wave or a raised open hand"},
    {"farewell", "emblem", "goodbye: a wave on parting"},
    {"point-addressee", "deictic", "pointing at the person spoken to (you)"},
    {"point-self", "deictic", "hand to the chest (I, me)"},
    {"offer", "metaphoric", "palm up toward the listener: here is something for you"},
    {"reprimand", "emblem", "a wagging index finger"},
    {"frustration", "metaphoric", "both hands thrown up and out"},
    {"agreement", "emblem", "a nod, an approving hand"},
    {"negation", "emblem", "a head shake, a hand sweeping away"},
    {"emphasis-beat", "beat", "a short down stroke on the stressed word"},
    {"enumeration", "metaphoric", "counting items off"},
    {"uncertainty-shrug", "emblem", "shoulders up, palms out"},
    {"welcome", "metaphoric", "arms opening toward the listener"},
    {"stop", "emblem", "a flat palm toward the listener"},
    {"thinking", "iconic", "a hand to the chin"},
    {"rest", nullptr, "idle/rest: standing, breathing; fills the time between gestures"},
};

}  // namespace

std::vector<std::string> seededFunctionNames() {
  std::vector<std::string> names;
  for (const Seed& f : kFunctions) names.push_back(f.name);
  return names;
}

namespace {

Status seedFunctions(const Connection& db) {
  AVATARA_TRY(insert, db.prepare("INSERT OR IGNORE INTO functions (name, gesture_type, description) VALUES (?1, ?2, ?3)"));
  for (const Seed& f : kFunctions) {
    insert.bind(1, f.name).bind(3, f.description);
    if (f.type) insert.bind(2, f.type);
    else insert.bindNull(2);
    AVATARA_CHECK(insert.run());
  }
  return success();
}

Status setVersion(const Connection& db, int version) {
  // PRAGMA takes no bound parameters; the value is our own integer, never input.
  return db.execute("PRAGMA user_version = " + std::to_string(version));
}

}  // namespace

Status createSchema(const Connection& db) {
  AVATARA_CHECK(db.execute(kSchemaVersion1));
  AVATARA_CHECK(seedFunctions(db));
  AVATARA_CHECK(db.execute("PRAGMA application_id = " + std::to_string(kApplicationId)));
  AVATARA_CHECK(setVersion(db, 1));
  return migrate(db, 1);
}

Status migrate(const Connection& db, int fromVersion) {
  if (fromVersion < 2) {
    AVATARA_CHECK(db.execute(kMigrationTo2));
    AVATARA_CHECK(setVersion(db, 2));
  }
  if (fromVersion < 3) {
    AVATARA_CHECK(db.execute(kMigrationTo3));
    AVATARA_CHECK(setVersion(db, 3));
  }
  if (fromVersion < 4) {
    AVATARA_CHECK(db.execute(kMigrationTo4));
    AVATARA_CHECK(setVersion(db, 4));
  }
  return success();
}

}  // namespace avatara::motiondb
