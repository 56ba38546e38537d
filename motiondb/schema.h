// The database's schema and its history. `PRAGMA user_version` holds the schema version and
// `PRAGMA application_id` marks the file as ours, so a foreign SQLite file is refused rather
// than written into. Opening a database of an older version migrates it in one transaction.
#pragma once

#include <string>
#include <vector>

#include "motiondb/sqlite.h"

namespace avatara::motiondb {

// 'AVDB'
inline constexpr long long kApplicationId = 0x41564442;
inline constexpr int kSchemaVersion = 4;

// The communicative functions every new database starts with (its taxonomy's seed).
std::vector<std::string> seededFunctionNames();

// Creates the current schema in an empty file and seeds the function taxonomy.
Status createSchema(const Connection& db);
// Brings a database of an older version up to kSchemaVersion.
Status migrate(const Connection& db, int fromVersion);

// The schema of version 1, as it was: kept so the migration test can make an old database.
extern const char* const kSchemaVersion1;

}  // namespace avatara::motiondb
