#include "motiondb/sqlite.h"

#include <cstring>
#include <utility>

#include <sqlite3.h>

namespace avatara::motiondb {

namespace {
constexpr int kBusyTimeoutMs = 10'000;
}

Statement::Statement(Statement&& other) noexcept : db_(other.db_), statement_(std::exchange(other.statement_, nullptr)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(statement_);
    db_ = other.db_;
    statement_ = std::exchange(other.statement_, nullptr);
  }
  return *this;
}

Statement::~Statement() { sqlite3_finalize(statement_); }

Statement& Statement::bind(int index, long long value) {
  sqlite3_bind_int64(statement_, index, value);
  return *this;
}
Statement& Statement::bind(int index, double value) {
  sqlite3_bind_double(statement_, index, value);
  return *this;
}
Statement& Statement::bind(int index, std::string_view text) {
  sqlite3_bind_text(statement_, index, text.data(), int(text.size()), SQLITE_TRANSIENT);
  return *this;
}
Statement& Statement::bind(int index, std::span<const std::byte> blob) {
  sqlite3_bind_blob64(statement_, index, blob.data(), blob.size(), SQLITE_TRANSIENT);
  return *this;
}
Statement& Statement::bindNull(int index) {
  sqlite3_bind_null(statement_, index);
  return *this;
}

Result<bool> Statement::step() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return Error{sqlite3_errmsg(db_)};
}

Status Statement::run() {
  for (;;) {
    AVATARA_TRY(row, step());
    if (!row) break;
  }
  reset();
  return success();
}

void Statement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

long long Statement::integer(int column) const { return sqlite3_column_int64(statement_, column); }
double Statement::real(int column) const { return sqlite3_column_double(statement_, column); }
std::string Statement::text(int column) const {
  const auto* p = sqlite3_column_text(statement_, column);
  return p ? std::string(reinterpret_cast<const char*>(p), std::size_t(sqlite3_column_bytes(statement_, column))) : std::string();
}
std::vector<std::byte> Statement::blob(int column) const {
  const void* p = sqlite3_column_blob(statement_, column);
  const auto n = std::size_t(sqlite3_column_bytes(statement_, column));
  std::vector<std::byte> out(n);
  if (n) std::memcpy(out.data(), p, n);
  return out;
}
bool Statement::isNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

Result<Connection> Connection::open(const std::filesystem::path& file, Mode mode) {
  const int flags = mode == Mode::ReadOnly || mode == Mode::Immutable ? SQLITE_OPEN_READONLY
                    : mode == Mode::ReadWriteCreate                   ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE
                                                                      : SQLITE_OPEN_READWRITE;
  Connection c;
  c.file_ = file;
  std::string name = file.string();
  if (mode == Mode::Immutable) {
    // A URI: the path's '%', '?' and '#' escaped, so any file name means itself.
    std::string uri = "file:";
    for (const char ch : std::filesystem::absolute(file).string()) {
      if (ch == '%' || ch == '?' || ch == '#') {
        char escaped[4];
        std::snprintf(escaped, sizeof escaped, "%%%02X", static_cast<unsigned char>(ch));
        uri += escaped;
      } else {
        uri += ch;
      }
    }
    name = uri + "?immutable=1";
  }
  const int rc = sqlite3_open_v2(name.c_str(), &c.db_, flags | SQLITE_OPEN_NOMUTEX | (mode == Mode::Immutable ? SQLITE_OPEN_URI : 0),
                                 nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = c.db_ ? sqlite3_errmsg(c.db_) : sqlite3_errstr(rc);
    return errorAt(file.string(), "cannot open the database (" + message + ")");
  }
  sqlite3_busy_timeout(c.db_, kBusyTimeoutMs);
  sqlite3_extended_result_codes(c.db_, 1);
  return c;
}

Result<Connection> Connection::openImage(const std::string& bytes, const std::filesystem::path& name) {
  Connection c;
  c.file_ = name;
  if (sqlite3_open_v2(":memory:", &c.db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK)
    return errorAt(name.string(), "cannot open the database image");
  // SQLite owns the copy and frees it with the connection.
  auto* copy = static_cast<unsigned char*>(sqlite3_malloc64(bytes.size()));
  if (!copy && !bytes.empty()) return errorAt(name.string(), "no memory for the database image");
  std::memcpy(copy, bytes.data(), bytes.size());
  const int rc = sqlite3_deserialize(c.db_, "main", copy, sqlite3_int64(bytes.size()), sqlite3_int64(bytes.size()),
                                     SQLITE_DESERIALIZE_FREEONCLOSE | SQLITE_DESERIALIZE_READONLY);
  if (rc != SQLITE_OK) return errorAt(name.string(), std::string("cannot read the database image (") + sqlite3_errstr(rc) + ")");
  sqlite3_extended_result_codes(c.db_, 1);
  return c;
}

Connection::Connection(Connection&& other) noexcept : db_(std::exchange(other.db_, nullptr)), file_(std::move(other.file_)) {}

Connection& Connection::operator=(Connection&& other) noexcept {
  if (this != &other) {
    sqlite3_close_v2(db_);
    db_ = std::exchange(other.db_, nullptr);
    file_ = std::move(other.file_);
  }
  return *this;
}

Connection::~Connection() { sqlite3_close_v2(db_); }

Result<Statement> Connection::prepare(std::string_view sql) const {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, sql.data(), int(sql.size()), &statement, nullptr) != SQLITE_OK) return Error{sqlite3_errmsg(db_)};
  return Statement(db_, statement);
}

Status Connection::execute(std::string_view sql) const {
  char* message = nullptr;
  const std::string text(sql);
  if (sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    std::string what = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    return Error{what};
  }
  return success();
}

Result<long long> Connection::scalar(std::string_view sql) const {
  AVATARA_TRY(statement, prepare(sql));
  AVATARA_TRY(row, statement.step());
  if (!row) return Error{"no row"};
  return statement.integer(0);
}

long long Connection::lastInsertId() const { return sqlite3_last_insert_rowid(db_); }
int Connection::changes() const { return sqlite3_changes(db_); }
std::string Connection::lastError() const { return sqlite3_errmsg(db_); }

bool Connection::inTransaction() const { return sqlite3_get_autocommit(db_) == 0; }

Result<long long> Connection::dataVersion() const { return scalar("PRAGMA data_version"); }

// Savepoints nest by name like a stack; one name serves every level.
Result<Transaction> Transaction::begin(const Connection& connection) {
  const bool nested = connection.inTransaction();
  AVATARA_CHECK(connection.execute(nested ? "SAVEPOINT avatara_nested" : "BEGIN IMMEDIATE"));
  return Transaction(&connection, nested);
}

Transaction::~Transaction() {
  if (!connection_) return;
  if (nested_) (void)connection_->execute("ROLLBACK TO avatara_nested; RELEASE avatara_nested");
  else (void)connection_->execute("ROLLBACK");
}

Status Transaction::commit() {
  const Connection* c = std::exchange(connection_, nullptr);
  if (nested_) {
    Status done = c->execute("RELEASE avatara_nested");
    if (!done) (void)c->execute("ROLLBACK TO avatara_nested; RELEASE avatara_nested");
    return done;
  }
  Status done = c->execute("COMMIT");
  if (!done) (void)c->execute("ROLLBACK");
  return done;
}

}  // namespace avatara::motiondb
