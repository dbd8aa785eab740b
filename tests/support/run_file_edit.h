// Edits a run file behind the store's back, as a damaged disk or a curious user would.
#pragma once

#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>

namespace dyret::test {

/// Runs SQL on a run file directly. @throws std::runtime_error when it does not run
inline void editRunFile(const std::filesystem::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error != nullptr ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  if (rc != SQLITE_OK) {
    throw std::runtime_error(path.string() + ": " + sql + ": " + message);
  }
}

/// A digest of a file and its -wal (what "nothing was written" compares).
inline std::string runFileDigest(const std::filesystem::path& path) {
  std::string digest;
  for (const char* suffix : {"", "-wal"}) {
    std::ifstream in(path.string() + suffix, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    digest += std::to_string(bytes.size()) + ":" + std::to_string(std::hash<std::string>{}(bytes)) + " ";
  }
  return digest;
}

}  // namespace dyret::test
