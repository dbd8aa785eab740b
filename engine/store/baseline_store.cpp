#include "engine/store/baseline_store.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/store/sqlite_statement.h"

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

/// The file as a connection; `what` (if any) says what could not be done.
sqlite3* connect(const std::filesystem::path& path, int flags, const std::string& what) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close_v2(db);
    throw StoreError(path.string() + ": " + (what.empty() ? message : what + " (" + message + ")"));
  }
  return db;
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
  sqlite::execute(db_, path_, sql);
}

BaselineManifest BaselineStore::readManifest() const {
  std::map<std::string, std::string> values;
  try {
    sqlite::Statement rows(db_, path_, "SELECT key, value FROM manifest");
    while (rows.step()) {
      values[rows.text(0)] = rows.text(1);
    }
  } catch (const StoreError& e) {
    fail("not a terrain baseline (" + std::string(e.what()).substr(path_.string().size() + 2) +
         ")");
  }
  if (values["format"] != kFormat) {
    fail("not a terrain baseline (format '" + values["format"] + "', expected " + kFormat + ")");
  }
  BaselineManifest m;
  m.robot = values["robot"];
  m.protocol = values["protocol"];
  m.surfaces = splitOnCommas(values["surfaces"]);
  try {
    m.seeds = std::stoi(values["seeds"]);
    m.frequency_hz = std::stod(values["frequency_hz"]);
  } catch (const std::exception&) {
    fail("manifest: seeds or frequency_hz is not a number");
  }
  if (values["surfaces"].empty() || m.seeds < 1 || !std::isfinite(m.frequency_hz)) {
    fail("manifest: no surfaces, seeds or frequency");
  }
  return m;
}

std::unique_ptr<BaselineStore> BaselineStore::open(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw StoreError(path.string() + ": no such baseline file");
  }
  std::unique_ptr<BaselineStore> store(
      new BaselineStore(connect(path, SQLITE_OPEN_READONLY, ""), path));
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
  sqlite3* db =
      connect(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, "cannot write the baseline");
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
      sqlite::Statement(db, store->path_, "INSERT INTO manifest (key, value) VALUES (?, ?)")
          .bind(1, key)
          .bind(2, value)
          .step();
    }
    store->execute("COMMIT");
  }
  store->manifest_ = store->readManifest();
  return store;
}

std::vector<BaselineWalk> BaselineStore::walks() const {
  sqlite::Statement rows(db_, path_,
                         "SELECT cell, surface, seed, status, speed_m_per_min, cost_of_transport, "
                         "roughness_mse_mm2, hardness FROM walks ORDER BY surface, cell, seed");
  std::vector<BaselineWalk> walks;
  while (rows.step()) {
    BaselineWalk w;
    w.cell = static_cast<int>(rows.integer(0));
    w.surface = rows.text(1);
    w.seed = static_cast<int>(rows.integer(2));
    w.status = rows.text(3);
    w.speed_m_per_min = rows.real(4);
    if (!rows.isNull(5)) {
      w.cost_of_transport = rows.real(5);
    }
    w.roughness_mse_mm2 = rows.real(6);
    w.hardness = rows.real(7);
    const bool finite = std::isfinite(w.speed_m_per_min) && std::isfinite(w.roughness_mse_mm2) &&
                        std::isfinite(w.hardness) &&
                        (!w.cost_of_transport || std::isfinite(*w.cost_of_transport));
    if (w.cell < 0 || w.cell > 24 || w.surface.empty() || w.seed < 0 || !finite ||
        (w.status != "ok" && w.status != "fell" && w.status != "invalid")) {
      fail("table walks: a row of cell " + std::to_string(w.cell) + ", surface '" + w.surface +
           "', seed " + std::to_string(w.seed) + " is not a walk");
    }
    walks.push_back(std::move(w));
  }
  return walks;
}

void BaselineStore::add(const BaselineWalk& w) {
  sqlite::Statement insert(db_, path_,
                           "INSERT OR REPLACE INTO walks (cell, surface, seed, status, "
                           "speed_m_per_min, cost_of_transport, roughness_mse_mm2, hardness) "
                           "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  insert.bind(1, w.cell).bind(2, w.surface).bind(3, w.seed).bind(4, w.status);
  insert.bind(5, w.speed_m_per_min);
  if (w.cost_of_transport) {
    insert.bind(6, *w.cost_of_transport);
  } else {
    insert.bindNull(6);
  }
  insert.bind(7, w.roughness_mse_mm2).bind(8, w.hardness);
  insert.step();
}

}  // namespace dyret
