// engine/store: the SQLite prepared statement and plain execution every store file uses; their
// errors name the store's file. Internal to engine/store.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/core/error.h"

namespace dyret::sqlite {

/// A prepared statement that finalises itself; its errors name the store's file.
class Statement {
 public:
  Statement(sqlite3* db, const std::filesystem::path& path, const char* sql)
      : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      fail();
    }
  }
  /// Borrows a statement prepared once (a StatementCache's): reset, not finalised, at the end.
  Statement(sqlite3* db, const std::filesystem::path& path, sqlite3_stmt* prepared)
      : db_(db), path_(path), stmt_(prepared), borrowed_(true) {}
  ~Statement() {
    if (borrowed_) {
      sqlite3_reset(stmt_);
      sqlite3_clear_bindings(stmt_);
    } else {
      sqlite3_finalize(stmt_);
    }
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, int v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, double v) { return check(sqlite3_bind_double(stmt_, i, v)); }
  Statement& bindNull(int i) { return check(sqlite3_bind_null(stmt_, i)); }
  Statement& bindBlob(int i, const void* data, std::size_t bytes) {
    return check(sqlite3_bind_blob64(stmt_, i, data, bytes, SQLITE_TRANSIENT));
  }
  Statement& bind(int i, const std::string& v) {
    return check(
        sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  /// true while there is a row.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) {
      return true;
    }
    if (rc != SQLITE_DONE) {
      fail();
    }
    return false;
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }
  bool isNull(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
  std::string blob(int column) const {
    const void* p = sqlite3_column_blob(stmt_, column);
    const int n = sqlite3_column_bytes(stmt_, column);
    return p == nullptr ? std::string()
                        : std::string(static_cast<const char*>(p), static_cast<std::size_t>(n));
  }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(stmt_, column);
    return p == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(p));
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) {
      fail();
    }
    return *this;
  }
  [[noreturn]] void fail() const { throw StoreError(path_.string() + ": " + sqlite3_errmsg(db_)); }
  sqlite3* db_;
  const std::filesystem::path& path_;
  sqlite3_stmt* stmt_{nullptr};
  bool borrowed_{false};
};

/// Runs SQL without results (several statements may follow one another).
inline void execute(sqlite3* db, const std::filesystem::path& path, const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : sqlite3_errmsg(db);
    sqlite3_free(error);
    throw StoreError(path.string() + ": " + message);
  }
}

}  // namespace dyret::sqlite
