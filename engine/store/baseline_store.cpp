#include "engine/store/baseline_store.h"

#include <sqlite3.h>

#include <cmath>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/format.h"

namespace dyret {

namespace {

constexpr const char* kFormat = "dyret-terrain-baseline/1";

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS manifest (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS walks (
  cell INTEGER NOT NULL, surface TEXT NOT NULL, seed INTEGER NOT NULL, status TEXT NOT NULL,
  speed_m_per_min REAL NOT NULL, cost_of_transport REAL, roughness_mse_mm2 REAL NOT NULL,
  hardness REAL NOT NULL, PRIMARY KEY (cell, surface, seed));
)";

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) {
    text += (text.empty() ? "" : ",") + item;
  }
  return text;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    items.push_back(item);
  }
  return items;
}

}  // namespace

BaselineStore::BaselineStore(sqlite3* db, std::filesystem::path path)
    : db_(db), path_(std::move(path)) {}

BaselineStore::~BaselineStore() {
  sqlite3_close_v2(db_);
}

void BaselineStore::fail(const std::string& what) const {
  throw StoreError(path_.string() + ": " + what);
}

void BaselineStore::execute(const char* sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    fail(message);
  }
}

BaselineManifest BaselineStore::readManifest() const {
  std::map<std::string, std::string> values;
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT key, value FROM manifest", -1, &statement, nullptr) !=
      SQLITE_OK) {
    fail("not a terrain baseline (" + std::string(sqlite3_errmsg(db_)) + ")");
  }
  while (sqlite3_step(statement) == SQLITE_ROW) {
    const auto* key = sqlite3_column_text(statement, 0);
    const auto* value = sqlite3_column_text(statement, 1);
    if (key != nullptr && value != nullptr) {
      values[reinterpret_cast<const char*>(key)] = reinterpret_cast<const char*>(value);
    }
  }
  sqlite3_finalize(statement);
  if (values["format"] != kFormat) {
    fail("not a terrain baseline (format '" + values["format"] + "', expected " + kFormat + ")");
  }
  BaselineManifest m;
  m.robot = values["robot"];
  m.protocol = values["protocol"];
  m.surfaces = split(values["surfaces"]);
  try {
    m.seeds = std::stoi(values["seeds"]);
    m.frequency_hz = std::stod(values["frequency_hz"]);
  } catch (const std::exception&) {
    fail("manifest: seeds or frequency_hz is not a number");
  }
  if (m.surfaces.empty() || m.seeds < 1 || !std::isfinite(m.frequency_hz)) {
    fail("manifest: no surfaces, seeds or frequency");
  }
  return m;
}

std::unique_ptr<BaselineStore> BaselineStore::open(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw StoreError(path.string() + ": no such baseline file");
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close_v2(db);
    throw StoreError(path.string() + ": " + message);
  }
  std::unique_ptr<BaselineStore> store(new BaselineStore(db, path));
  store->manifest_ = store->readManifest();
  store->walks();  // every row is checked before anyone uses the file
  return store;
}

std::unique_ptr<BaselineStore> BaselineStore::createOrResume(const std::filesystem::path& path,
                                                             const BaselineManifest& manifest) {
  const bool existed = std::filesystem::exists(path);
  if (existed) {
    const BaselineManifest saved = open(path)->manifest();  // checked whole, read-only
    if (!(saved == manifest)) {
      throw StoreError(path.string() + ": a baseline of " + joined(saved.surfaces) + " (" +
                       std::to_string(saved.seeds) + " seeds, " + saved.protocol + ", " +
                       saved.robot + "); this one is of " + joined(manifest.surfaces) + " (" +
                       std::to_string(manifest.seeds) + " seeds, " + manifest.protocol + ", " +
                       manifest.robot + "): choose another --out");
    }
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close_v2(db);
    throw StoreError(path.string() + ": cannot write the baseline (" + message + ")");
  }
  std::unique_ptr<BaselineStore> store(new BaselineStore(db, path));
  store->execute("PRAGMA journal_mode=WAL");
  store->execute("PRAGMA synchronous=NORMAL");
  if (!existed) {
    store->execute("BEGIN IMMEDIATE");
    store->execute(kSchema);
    const std::map<std::string, std::string> values = {
        {"format", kFormat},
        {"robot", manifest.robot},
        {"protocol", manifest.protocol},
        {"surfaces", joined(manifest.surfaces)},
        {"seeds", std::to_string(manifest.seeds)},
        {"frequency_hz", formatFixed(manifest.frequency_hz, 6)}};
    for (const auto& [key, value] : values) {
      sqlite3_stmt* statement = nullptr;
      sqlite3_prepare_v2(db, "INSERT INTO manifest (key, value) VALUES (?, ?)", -1, &statement,
                         nullptr);
      sqlite3_bind_text(statement, 1, key.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(statement, 2, value.c_str(), -1, SQLITE_TRANSIENT);
      const int rc = sqlite3_step(statement);
      sqlite3_finalize(statement);
      if (rc != SQLITE_DONE) {
        store->fail(std::string("cannot write the manifest (") + sqlite3_errmsg(db) + ")");
      }
    }
    store->execute("COMMIT");
  }
  store->manifest_ = store->readManifest();
  return store;
}

std::vector<BaselineWalk> BaselineStore::walks() const {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "SELECT cell, surface, seed, status, speed_m_per_min, cost_of_transport, "
                         "roughness_mse_mm2, hardness FROM walks ORDER BY surface, cell, seed",
                         -1, &statement, nullptr) != SQLITE_OK) {
    fail("table walks: " + std::string(sqlite3_errmsg(db_)));
  }
  std::vector<BaselineWalk> walks;
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(statement)) == SQLITE_ROW) {
    BaselineWalk w;
    w.cell = sqlite3_column_int(statement, 0);
    const auto* surface = sqlite3_column_text(statement, 1);
    w.surface = surface != nullptr ? reinterpret_cast<const char*>(surface) : "";
    w.seed = sqlite3_column_int(statement, 2);
    const auto* status = sqlite3_column_text(statement, 3);
    w.status = status != nullptr ? reinterpret_cast<const char*>(status) : "";
    w.speed_m_per_min = sqlite3_column_double(statement, 4);
    if (sqlite3_column_type(statement, 5) != SQLITE_NULL) {
      w.cost_of_transport = sqlite3_column_double(statement, 5);
    }
    w.roughness_mse_mm2 = sqlite3_column_double(statement, 6);
    w.hardness = sqlite3_column_double(statement, 7);
    const bool finite = std::isfinite(w.speed_m_per_min) && std::isfinite(w.roughness_mse_mm2) &&
                        std::isfinite(w.hardness) &&
                        (!w.cost_of_transport || std::isfinite(*w.cost_of_transport));
    if (w.cell < 0 || w.cell > 24 || w.surface.empty() || w.seed < 0 || !finite ||
        (w.status != "ok" && w.status != "fell" && w.status != "invalid")) {
      sqlite3_finalize(statement);
      fail("table walks: a row of cell " + std::to_string(w.cell) + ", surface '" + w.surface +
           "', seed " + std::to_string(w.seed) + " is not a walk");
    }
    walks.push_back(std::move(w));
  }
  sqlite3_finalize(statement);
  if (rc != SQLITE_DONE) {
    fail("table walks: " + std::string(sqlite3_errmsg(db_)));
  }
  return walks;
}

void BaselineStore::add(const BaselineWalk& w) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "INSERT OR REPLACE INTO walks (cell, surface, seed, status, "
                         "speed_m_per_min, cost_of_transport, roughness_mse_mm2, hardness) "
                         "VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                         -1, &statement, nullptr) != SQLITE_OK) {
    fail(sqlite3_errmsg(db_));
  }
  sqlite3_bind_int(statement, 1, w.cell);
  sqlite3_bind_text(statement, 2, w.surface.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(statement, 3, w.seed);
  sqlite3_bind_text(statement, 4, w.status.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(statement, 5, w.speed_m_per_min);
  if (w.cost_of_transport) {
    sqlite3_bind_double(statement, 6, *w.cost_of_transport);
  } else {
    sqlite3_bind_null(statement, 6);
  }
  sqlite3_bind_double(statement, 7, w.roughness_mse_mm2);
  sqlite3_bind_double(statement, 8, w.hardness);
  const int rc = sqlite3_step(statement);
  sqlite3_finalize(statement);
  if (rc != SQLITE_DONE) {
    fail("cannot write a walk (" + std::string(sqlite3_errmsg(db_)) + ")");
  }
}

}  // namespace dyret
