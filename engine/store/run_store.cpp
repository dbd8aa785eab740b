#include "engine/store/run_store.h"

#include <sqlite3.h>

#include <chrono>
#include <cstring>
#include <ctime>

#include "engine/core/error.h"
#include "engine/io/run_json.h"

namespace dyret {

namespace {

const char* kSchema = R"sql(
CREATE TABLE manifest (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE individuals (
  id INTEGER PRIMARY KEY, generation INTEGER NOT NULL, genes TEXT NOT NULL, parents TEXT NOT NULL,
  created_at TEXT NOT NULL);
CREATE TABLE evaluations (
  id INTEGER PRIMARY KEY AUTOINCREMENT, individual_id INTEGER NOT NULL, kind TEXT NOT NULL,
  attempt INTEGER NOT NULL, status TEXT NOT NULL, reason TEXT NOT NULL, disposition TEXT NOT NULL,
  objectives TEXT NOT NULL, measurements TEXT NOT NULL, backend TEXT NOT NULL,
  environment TEXT NOT NULL, noise_seed INTEGER NOT NULL, wall_s REAL NOT NULL,
  finished_at TEXT NOT NULL);
CREATE INDEX evaluations_by_individual ON evaluations (individual_id);
CREATE TABLE events (
  id INTEGER PRIMARY KEY AUTOINCREMENT, at TEXT NOT NULL, kind TEXT NOT NULL,
  individual_id INTEGER NOT NULL, message TEXT NOT NULL);
CREATE TABLE generations (
  idx INTEGER PRIMARY KEY, evaluations INTEGER NOT NULL, hypervolume REAL NOT NULL,
  population TEXT NOT NULL);
CREATE TABLE algorithm_state (
  id INTEGER PRIMARY KEY CHECK (id = 1), generation INTEGER NOT NULL, state TEXT NOT NULL);
CREATE TABLE samples (evaluation_id INTEGER PRIMARY KEY, data BLOB NOT NULL);
)sql";

std::string nowUtc() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

/// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw StoreError(std::string("run database: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, int v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, double v) { return check(sqlite3_bind_double(stmt_, i, v)); }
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
      throw StoreError(std::string("run database: ") + sqlite3_errmsg(db_));
    }
    return false;
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }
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
      throw StoreError(std::string("run database: ") + sqlite3_errmsg(db_));
    }
    return *this;
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_{nullptr};
};

/// BEGIN IMMEDIATE ... COMMIT, rolled back when left by an exception.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { run("BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (!committed_) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
  }
  void commit() {
    run("COMMIT");
    committed_ = true;
  }

 private:
  void run(const char* sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string message = error != nullptr ? error : "unknown error";
      sqlite3_free(error);
      throw StoreError("run database: " + message);
    }
  }
  sqlite3* db_;
  bool committed_{false};
};

}  // namespace

RunStore::RunStore(sqlite3* db, std::filesystem::path path) : db_(db), path_(std::move(path)) {}

RunStore::~RunStore() {
  sqlite3_close_v2(db_);
}

void RunStore::fail(const std::string& what) const {
  throw StoreError(path_.string() + ": " + what);
}

void RunStore::execute(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    fail(message);
  }
}

std::unique_ptr<RunStore> RunStore::create(const std::filesystem::path& path,
                                           const std::string& config_text,
                                           const std::map<std::string, std::string>& manifest,
                                           bool overwrite) {
  std::error_code error;
  if (std::filesystem::exists(path, error)) {
    if (!overwrite) {
      throw StoreError(path.string() +
                       ": a run already exists there (choose another --out, or --overwrite)");
    }
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(path.string() + suffix, error);
    }
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close_v2(db);
    throw StoreError(path.string() + ": " + message);
  }
  std::unique_ptr<RunStore> store(new RunStore(db, path));
  sqlite3_busy_timeout(db, 10000);
  store->execute("PRAGMA journal_mode=WAL");
  store->execute("PRAGMA synchronous=NORMAL");
  Transaction transaction(db);
  store->execute(kSchema);
  std::map<std::string, std::string> all = manifest;
  all["format"] = kRunFormat;
  all["schema_version"] = std::to_string(kRunSchemaVersion);
  all["config"] = config_text;
  all["created_at"] = nowUtc();
  all["sqlite_version"] = sqlite3_libversion();
  for (const auto& [key, value] : all) {
    Statement(db, "INSERT INTO manifest (key, value) VALUES (?, ?)")
        .bind(1, key)
        .bind(2, value)
        .step();
  }
  transaction.commit();
  store->backend_ = all["backend"];
  return store;
}

std::unique_ptr<RunStore> RunStore::open(const std::filesystem::path& path, bool read_only) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw StoreError(path.string() + ": no such run file");
  }
  sqlite3* db = nullptr;
  const int flags =
      (read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE) | SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close_v2(db);
    throw StoreError(path.string() + ": " + message);
  }
  std::unique_ptr<RunStore> store(new RunStore(db, path));
  sqlite3_busy_timeout(db, 10000);
  // Is it ours, and a version we read? (A corrupt or foreign file fails here, untouched.)
  std::map<std::string, std::string> manifest;
  try {
    manifest = store->manifest();
  } catch (const StoreError& e) {
    const std::string what = e.what();
    if (what.find("no such table") != std::string::npos) {
      store->fail("not a DyRET run (no manifest)");
    }
    store->fail("not a readable run database (" + what.substr(what.find(':') + 2) + ")");
  }
  if (manifest["format"] != kRunFormat) {
    store->fail("not a DyRET run (format '" + manifest["format"] + "')");
  }
  const int version = std::atoi(manifest["schema_version"].c_str());
  if (version > kRunSchemaVersion) {
    store->fail("written by a newer program (schema " + manifest["schema_version"] +
                ", this program reads " + std::to_string(kRunSchemaVersion) + ")");
  }
  if (version < 1) {
    store->fail("bad schema version '" + manifest["schema_version"] + "'");
  }
  store->backend_ = manifest["backend"];
  return store;
}

void RunStore::recordIndividuals(const std::vector<Individual>& individuals) {
  Transaction transaction(db_);
  for (const Individual& ind : individuals) {
    Statement(db_,
              "INSERT OR REPLACE INTO individuals (id, generation, genes, parents, created_at) "
              "VALUES (?, ?, ?, ?, ?)")
        .bind(1, ind.id)
        .bind(2, ind.generation)
        .bind(3, numbersToJson(ind.genes))
        .bind(4, idsToJson(ind.parents))
        .bind(5, nowUtc())
        .step();
  }
  transaction.commit();
}

void RunStore::recordEvaluation(const Individual& individual, const EvaluationRequest& request,
                                const EvaluationOutcome& outcome, Disposition disposition,
                                const Nsga2State& state) {
  Transaction transaction(db_);
  Statement(db_,
            "INSERT INTO evaluations (individual_id, kind, attempt, status, reason, disposition, "
            "objectives, "
            "measurements, backend, environment, noise_seed, wall_s, finished_at) "
            "VALUES (?, 'evolution', ?, ?, ?, ?, ?, ?, ?, '{}', ?, ?, ?)")
      .bind(1, individual.id)
      .bind(2, request.attempt)
      .bind(3, std::string(statusName(outcome.status)))
      .bind(4, outcome.reason)
      .bind(5, std::string(dispositionName(disposition)))
      .bind(6, numbersToJson(outcome.objectives))
      .bind(7, measurementsToJson(outcome.measurements))
      .bind(8, backend_)
      .bind(9, static_cast<std::int64_t>(request.noise_seed & 0x7fffffffffffffffULL))
      .bind(10, outcome.wall_s)
      .bind(11, nowUtc())
      .step();
  if (!outcome.samples.empty()) {
    // Raw samples as packed floats, one row per evaluation.
    Statement insert(db_,
                     "INSERT INTO samples (evaluation_id, data) VALUES (last_insert_rowid(), ?)");
    insert.bindBlob(1, outcome.samples.data(), outcome.samples.size() * sizeof(SensorSample));
    insert.step();
  }
  if (disposition == Disposition::kDiscarded || state.generation != saved_generation_) {
    writeState(state);
  }
  transaction.commit();
}

void RunStore::writeState(const Nsga2State& state) {
  Statement(db_, "INSERT OR REPLACE INTO algorithm_state (id, generation, state) VALUES (1, ?, ?)")
      .bind(1, state.generation)
      .bind(2, nsga2StateToJson(state))
      .step();
  saved_generation_ = state.generation;
}

void RunStore::saveState(const Nsga2State& state) {
  Transaction transaction(db_);
  writeState(state);
  transaction.commit();
}

void RunStore::recordGeneration(int index, std::int64_t evaluations, double hypervolume,
                                const std::vector<Individual>& population) {
  std::vector<std::int64_t> ids;
  for (const Individual& ind : population) {
    ids.push_back(ind.id);
  }
  Transaction transaction(db_);
  Statement(db_,
            "INSERT OR REPLACE INTO generations (idx, evaluations, hypervolume, population) VALUES "
            "(?, ?, ?, ?)")
      .bind(1, index)
      .bind(2, evaluations)
      .bind(3, hypervolume)
      .bind(4, idsToJson(ids))
      .step();
  transaction.commit();
}

void RunStore::recordEvent(const std::string& kind, std::int64_t individual_id,
                           const std::string& message) {
  Transaction transaction(db_);
  Statement(db_, "INSERT INTO events (at, kind, individual_id, message) VALUES (?, ?, ?, ?)")
      .bind(1, nowUtc())
      .bind(2, kind)
      .bind(3, individual_id)
      .bind(4, message)
      .step();
  transaction.commit();
}

void RunStore::recordReevaluation(std::int64_t individual_id, const EvaluationOutcome& outcome,
                                  const std::string& environment_json, const std::string& backend) {
  Transaction transaction(db_);
  Statement(db_,
            "INSERT INTO evaluations (individual_id, kind, attempt, status, reason, disposition, "
            "objectives, "
            "measurements, backend, environment, noise_seed, wall_s, finished_at) "
            "VALUES (?, 'reevaluation', 1, ?, ?, 'sample', ?, ?, ?, ?, 0, ?, ?)")
      .bind(1, individual_id)
      .bind(2, std::string(statusName(outcome.status)))
      .bind(3, outcome.reason)
      .bind(4, numbersToJson(outcome.objectives))
      .bind(5, measurementsToJson(outcome.measurements))
      .bind(6, backend)
      .bind(7, environment_json)
      .bind(8, outcome.wall_s)
      .bind(9, nowUtc())
      .step();
  transaction.commit();
}

std::map<std::string, std::string> RunStore::manifest() const {
  std::map<std::string, std::string> values;
  Statement statement(db_, "SELECT key, value FROM manifest");
  while (statement.step()) {
    values[statement.text(0)] = statement.text(1);
  }
  return values;
}

std::string RunStore::configText() const {
  return manifest()["config"];
}

std::optional<Nsga2State> RunStore::latestState() const {
  Statement statement(db_, "SELECT state FROM algorithm_state WHERE id = 1");
  if (!statement.step()) {
    return std::nullopt;
  }
  Nsga2State state;
  try {
    state = nsga2StateFromJson(statement.text(0));
  } catch (const StoreError& e) {
    fail(e.what());
  }
  // Replay the evaluations told since the state was saved (telling does not draw random
  // numbers until a generation completes, and a completed generation is always saved).
  std::map<std::int64_t, Individual*> untold;
  for (Individual& ind : state.pending) {
    if (!ind.evaluated) {
      untold[ind.id] = &ind;
    }
  }
  const std::string worst = manifest()["worst_objectives"];
  for (const StoredEvaluation& e : evaluations()) {
    const auto it = untold.find(e.individual_id);
    if (e.kind != "evolution" || it == untold.end()) {
      continue;
    }
    if (e.disposition == "told" || e.disposition == "scored_worst") {
      it->second->objectives = e.disposition == "told" ? e.objectives : numbersFromJson(worst);
      it->second->evaluated = true;
      untold.erase(it);
    }
  }
  return state;
}

std::vector<StoredIndividual> RunStore::individuals() const {
  std::vector<StoredIndividual> out;
  Statement statement(db_, "SELECT id, generation, genes, parents FROM individuals ORDER BY id");
  while (statement.step()) {
    out.push_back({statement.integer(0), static_cast<int>(statement.integer(1)),
                   numbersFromJson(statement.text(2)), idsFromJson(statement.text(3))});
  }
  return out;
}

std::optional<StoredIndividual> RunStore::individual(std::int64_t id) const {
  Statement statement(db_, "SELECT id, generation, genes, parents FROM individuals WHERE id = ?");
  statement.bind(1, id);
  if (!statement.step()) {
    return std::nullopt;
  }
  return StoredIndividual{statement.integer(0), static_cast<int>(statement.integer(1)),
                          numbersFromJson(statement.text(2)), idsFromJson(statement.text(3))};
}

std::vector<StoredEvaluation> RunStore::evaluations() const {
  std::vector<StoredEvaluation> out;
  Statement statement(
      db_,
      "SELECT id, individual_id, kind, attempt, status, reason, disposition, objectives, "
      "measurements, backend, environment, wall_s, finished_at FROM evaluations ORDER BY id");
  while (statement.step()) {
    StoredEvaluation e;
    e.id = statement.integer(0);
    e.individual_id = statement.integer(1);
    e.kind = statement.text(2);
    e.attempt = static_cast<int>(statement.integer(3));
    e.status = statement.text(4);
    e.reason = statement.text(5);
    e.disposition = statement.text(6);
    e.objectives = numbersFromJson(statement.text(7));
    e.measurements = measurementsFromJson(statement.text(8));
    e.backend = statement.text(9);
    e.environment = statement.text(10);
    e.wall_s = statement.real(11);
    e.finished_at = statement.text(12);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<StoredGeneration> RunStore::generations() const {
  std::vector<StoredGeneration> out;
  Statement statement(
      db_, "SELECT idx, evaluations, hypervolume, population FROM generations ORDER BY idx");
  while (statement.step()) {
    out.push_back({static_cast<int>(statement.integer(0)), statement.integer(1), statement.real(2),
                   idsFromJson(statement.text(3))});
  }
  return out;
}

std::vector<SensorSample> RunStore::samples(std::int64_t evaluation_id) const {
  Statement statement(db_, "SELECT data FROM samples WHERE evaluation_id = ?");
  statement.bind(1, evaluation_id);
  std::vector<SensorSample> out;
  if (statement.step()) {
    const std::string bytes = statement.blob(0);
    out.resize(bytes.size() / sizeof(SensorSample));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(SensorSample));
  }
  return out;
}

std::vector<StoredEvent> RunStore::events() const {
  std::vector<StoredEvent> out;
  Statement statement(db_, "SELECT id, at, kind, individual_id, message FROM events ORDER BY id");
  while (statement.step()) {
    out.push_back({statement.integer(0), statement.text(1), statement.text(2), statement.integer(3),
                   statement.text(4)});
  }
  return out;
}

}  // namespace dyret
