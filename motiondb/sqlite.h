// A thin RAII layer over the SQLite C API: a connection, prepared statements with bound
// parameters (the only way values reach SQL here), and a transaction that rolls back unless
// committed. Errors come back as Result values carrying SQLite's own message.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/result.h"

struct sqlite3;
struct sqlite3_stmt;

namespace avatara::motiondb {

class Statement {
 public:
  Statement() = default;
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  // Parameters are numbered from 1, as in SQL's ?1, ?2, ...
  Statement& bind(int index, long long value);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);
  Statement& bind(int index, std::span<const std::byte> blob);
  Statement& bindNull(int index);

  // Steps once: true while a row is ready, false when done; an error on failure.
  Result<bool> step();
  // Steps to the end (statements without rows).
  Status run();
  void reset();

  long long integer(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  std::vector<std::byte> blob(int column) const;
  bool isNull(int column) const;

 private:
  friend class Connection;
  Statement(sqlite3* db, sqlite3_stmt* statement) : db_(db), statement_(statement) {}
  sqlite3* db_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
};

class Connection {
 public:
  // Immutable: read-only on a medium nobody writes (a read-only file system): SQLite then
  // needs no -shm beside a WAL database, which it could not make there.
  enum class Mode { ReadWrite, ReadWriteCreate, ReadOnly, Immutable };
  static Result<Connection> open(const std::filesystem::path& file, Mode mode);
  // A database image held in memory (a package's entry), read-only; `name` is what messages call it.
  static Result<Connection> openImage(const std::string& bytes, const std::filesystem::path& name);

  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;
  Connection(const Connection&) = delete;
  ~Connection();

  Result<Statement> prepare(std::string_view sql) const;
  // Runs statements without parameters (schema scripts, pragmas).
  Status execute(std::string_view sql) const;
  // The first column of the first row of a query without parameters.
  Result<long long> scalar(std::string_view sql) const;
  long long lastInsertId() const;
  int changes() const;
  // Inside BEGIN ... COMMIT (a Transaction, or SQL of its own)?
  bool inTransaction() const;
  // Changes whenever another connection commits to the file (PRAGMA data_version): how a
  // program holding the database open notices writes from elsewhere. Its own commits do not
  // change it.
  Result<long long> dataVersion() const;
  std::string lastError() const;
  const std::filesystem::path& file() const { return file_; }

 private:
  Connection() = default;
  sqlite3* db_ = nullptr;
  std::filesystem::path file_;
};

// BEGIN IMMEDIATE (the write lock up front, so two writers queue on the busy timeout rather
// than deadlock on an upgrade), rolled back by the destructor unless commit() was called.
// Begun inside another transaction it is a SAVEPOINT: its rollback undoes only its own work,
// and its commit becomes durable with the outer one. That lets an edit be composed of edits
// (an import of many clips, an undo command that checks the state before and after).
class Transaction {
 public:
  static Result<Transaction> begin(const Connection& connection);
  Transaction(Transaction&& other) noexcept : connection_(other.connection_), nested_(other.nested_) {
    other.connection_ = nullptr;
  }
  Transaction(const Transaction&) = delete;
  ~Transaction();
  Status commit();

 private:
  Transaction(const Connection* c, bool nested) : connection_(c), nested_(nested) {}
  const Connection* connection_;
  bool nested_;
};

}  // namespace avatara::motiondb
