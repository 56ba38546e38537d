// What the Database's files share (database.cpp, database_import.cpp, database_edits.cpp,
// database_graph.cpp, database_check.cpp): error messages naming the file, statement
// preparation, and small readers. Not for use outside motiondb.
#pragma once

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "motiondb/sqlite.h"
#include "runtime/body/keyframe_clip.h"
#include "runtime/core/result.h"

namespace avatara::motiondb::detail {

inline std::span<const std::byte> bytesOf(const std::vector<float>& v) {
  return {reinterpret_cast<const std::byte*>(v.data()), v.size() * sizeof(float)};
}

inline bool isSyncPoint(const std::string& name) {
  return std::any_of(std::begin(body::kSyncPoints), std::end(body::kSyncPoints), [&](const char* s) { return name == s; });
}

inline Error at(const Connection& db, const std::string& what) { return errorAt(db.file().string(), what); }

inline Status wrap(const Connection& db, Status s) {
  if (!s) return at(db, s.error().message);
  return s;
}

}  // namespace avatara::motiondb::detail

// Statements are prepared per call: edits are rare and small, and a prepared statement must
// not outlive a failed transaction's rollback anyway.
#define DB_PREPARE(var, sql)                                                  \
  auto var##_result = db_.prepare(sql);                                       \
  if (!var##_result) return detail::at(db_, var##_result.error().message);    \
  Statement& var = var##_result.value()
