// Small RAII wrappers over the SQLite C API: a connection (Database), a prepared statement (Statement) and a
// transaction (Transaction) that rolls back unless committed. Failures throw StoreError with SQLite's message
// and the SQL that failed; a store fault is a runtime fault (DESIGN section 7), not bad user input.
// Thread-safety: not thread-safe; one thread uses a connection at a time (the owner serialises access).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace smc::store {

class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Database {
 public:
  // Opens (creating when missing) and configures the connection: WAL journal, NORMAL sync (durable against a
  // process crash, which is what "a crash loses at most the last second" needs), a busy timeout.
  explicit Database(const std::filesystem::path& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Runs one or more statements without results.
  void exec(std::string_view sql);
  std::string journal_mode();
  std::int64_t last_insert_id() const;
  int changes() const;
  sqlite3* handle() const { return db_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based as in SQLite. NaN and nullopt bind NULL.
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);
  Statement& bind(int index, const std::optional<std::int64_t>& value);
  Statement& bind_null(int index);

  // Steps once: true when a row is available, false when done.
  bool step();
  // Steps a statement that returns no rows.
  void run();
  // Ready to run again with new bindings.
  void reset();

  bool is_null(int column) const;
  std::int64_t integer(int column) const;
  std::optional<std::int64_t> optional_integer(int column) const;
  // NaN for NULL.
  double real(int column) const;
  // Valid until the next step or reset.
  std::string_view text(int column) const;

 private:
  [[noreturn]] void fail(const char* what) const;

  Database& db_;
  sqlite3_stmt* statement_ = nullptr;
  std::string sql_;
};

// BEGIN IMMEDIATE on construction (takes the write lock at once, so a batch never fails half-way on a
// lock upgrade); ROLLBACK in the destructor unless commit() was called.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace smc::store
