#include "engine/store/run_store.h"

#include <sqlite3.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <set>
#include <unordered_map>

#include "engine/core/build_info.h"
#include "engine/core/error.h"
#include "engine/core/text_file.h"
#include "engine/store/crash_points.h"
#include "engine/store/run_json.h"
#include "engine/store/sqlite_statement.h"

namespace dyret {

using sqlite::Statement;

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

// Schema 2: who writes the run (at most one row).
const char* kWriterSchema = R"sql(
CREATE TABLE IF NOT EXISTS writer (
  id INTEGER PRIMARY KEY CHECK (id = 1), pid INTEGER NOT NULL, host TEXT NOT NULL,
  process_start TEXT NOT NULL, started_at TEXT NOT NULL, heartbeat REAL NOT NULL,
  program TEXT NOT NULL);
)sql";

double unixSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string nowUtc() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

}  // namespace

/// The statements of the writes every evaluation makes, each prepared once: parsing them again
/// for every evaluation was a third of rank 0's cost. Used only inside a Write (under the
/// store's write mutex), one statement of a text at a time.
class RunStore::StatementCache {
 public:
  StatementCache(sqlite3* db, const std::filesystem::path& path) : db_(db), path_(path) {}
  ~StatementCache() {
    for (const auto& [sql, stmt] : statements_) {
      sqlite3_finalize(stmt);
    }
  }
  StatementCache(const StatementCache&) = delete;
  StatementCache& operator=(const StatementCache&) = delete;

  Statement operator()(const char* sql) {
    auto it = statements_.find(sql);
    if (it == statements_.end()) {
      sqlite3_stmt* stmt = nullptr;
      if (sqlite3_prepare_v3(db_, sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt, nullptr) !=
          SQLITE_OK) {
        throw StoreError(path_.string() + ": " + sqlite3_errmsg(db_));
      }
      it = statements_.emplace(sql, stmt).first;
    }
    return Statement(db_, path_, it->second);
  }

 private:
  sqlite3* db_;
  const std::filesystem::path& path_;
  std::unordered_map<std::string, sqlite3_stmt*> statements_;
};

namespace {

/// BEGIN IMMEDIATE ... COMMIT, rolled back when left by an exception.
class Transaction {
 public:
  Transaction(sqlite3* db, const std::filesystem::path& path) : db_(db), path_(path) {
    sqlite::execute(db_, path_, "BEGIN IMMEDIATE");
  }
  /// The same with BEGIN and COMMIT from the store's prepared statements.
  explicit Transaction(RunStore::StatementCache& cache, sqlite3* db,
                       const std::filesystem::path& path)
      : db_(db), path_(path), cache_(&cache) {
    cache("BEGIN IMMEDIATE").step();
  }
  ~Transaction() {
    if (!committed_) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  /// @param crash_point false for writes whose timing is not the run's (the heartbeat), so the
  /// crash points count the same writes in every run
  void commit(bool crash_point = true) {
    if (crash_point) {
      CrashPoints::beforeCommit();
    }
    if (cache_ != nullptr) {
      (*cache_)("COMMIT").step();
    } else {
      sqlite::execute(db_, path_, "COMMIT");
    }
    committed_ = true;
    if (crash_point) {
      CrashPoints::afterCommit();
    }
  }

 private:
  sqlite3* db_;
  const std::filesystem::path& path_;
  RunStore::StatementCache* cache_{nullptr};
  bool committed_{false};
};

/// A StoreError's message without the "PATH: " it starts with.
std::string reasonOf(const StoreError& error, const std::filesystem::path& path) {
  const std::string what = error.what();
  return what.substr(std::min(what.size(), path.string().size() + 2));
}

/// A file name as an SQLite URI (for immutable=1): %, ? and # escaped.
std::string uriFor(const std::filesystem::path& path) {
  std::string uri = "file:";
  for (const char c : std::filesystem::absolute(path).string()) {
    if (c == '%' || c == '?' || c == '#' || static_cast<unsigned char>(c) < 0x20) {
      char escaped[4];
      std::snprintf(escaped, sizeof(escaped), "%%%02X", static_cast<unsigned char>(c));
      uri += escaped;
    } else {
      uri += c;
    }
  }
  return uri + "?immutable=1";
}

std::uintmax_t sizeOr0(const std::string& path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  return error ? 0 : size;
}

void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

/// Runs `read` on a column's JSON text; a bad payload names the table, the row and the field.
template <typename Read>
auto parsed(const RunStore& store, const char* table, std::int64_t row, const char* field,
            const std::string& text, Read read) {
  try {
    return read(text);
  } catch (const std::exception& e) {
    store.fail(std::string("table ") + table + ", row " + std::to_string(row) + ", field " + field +
               ": not valid (" + std::string(e.what()).substr(0, 120) + ")");
  }
}

/// The runs this process writes: two stores of one process on one file would both pass the
/// owner check, so the process keeps its own list.
class WrittenHere {
 public:
  static bool claim(const std::filesystem::path& path) {
    std::lock_guard lock(mutex());
    return paths().insert(key(path)).second;
  }
  static void release(const std::filesystem::path& path) {
    std::lock_guard lock(mutex());
    paths().erase(key(path));
  }

 private:
  static std::string key(const std::filesystem::path& path) {
    std::error_code error;
    const auto canonical = std::filesystem::weakly_canonical(path, error);
    return error ? path.string() : canonical.string();
  }
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static std::set<std::string>& paths() {
    static std::set<std::string> p;
    return p;
  }
};

}  // namespace

std::string RunWriter::describe() const {
  return "pid " + std::to_string(process.pid) + " on " + process.host + " (since " + started_at +
         ", last heartbeat " +
         std::to_string(static_cast<long long>(std::lround(heartbeat_age_s))) + " s ago)";
}

/// A write transaction that first checks this process still is the run's writer (a process
/// that was stopped long enough to be taken over must not write beside the new writer).
class RunStore::Write {
 public:
  explicit Write(RunStore& store, bool needs_writer = true)
      : lock_(store.write_mutex_), transaction_(*store.statements_, store.db_, store.path_) {
    if (!needs_writer) {
      return;
    }
    if (!store.writer_) {
      store.fail("not opened as this run's writer");
    }
    Statement row =
        (*store.statements_)("SELECT pid, host, process_start FROM writer WHERE id = 1");
    if (!row.step() || ProcessIdentity{row.integer(0), row.text(1), row.text(2)} != store.self_) {
      store.fail("another process took over this run while this one was stalled; it stops here");
    }
  }
  void commit(bool crash_point = true) { transaction_.commit(crash_point); }

 private:
  std::lock_guard<std::mutex> lock_;
  Transaction transaction_;
};

RunStore::RunStore(sqlite3* db, std::filesystem::path path, RunAccess access)
    : db_(db),
      path_(std::move(path)),
      access_(access),
      self_(currentProcess()),
      statements_(std::make_unique<StatementCache>(db_, path_)) {}

RunStore::~RunStore() {
  try {
    flush();  // the steps recorded are complete evaluations: kept
  } catch (const std::exception&) {
    // rolled back below; a resume evaluates them again
  }
  group_.reset();  // before the heartbeat, which waits for the write mutex, is joined
  stopWriting();
  statements_.reset();  // finalised before the connection closes
  sqlite3_close_v2(db_);
}

void RunStore::fail(const std::string& what) const {
  throw StoreError(path_.string() + ": " + what);
}

void RunStore::execute(const std::string& sql) const {
  sqlite::execute(db_, path_, sql.c_str());
}

sqlite3* RunStore::connect(const std::filesystem::path& path, int flags, bool immutable) {
  sqlite3* db = nullptr;
  const std::string name = immutable ? uriFor(path) : path.string();
  if (sqlite3_open_v2(name.c_str(), &db,
                      flags | SQLITE_OPEN_FULLMUTEX | (immutable ? SQLITE_OPEN_URI : 0),
                      nullptr) != SQLITE_OK) {
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close_v2(db);
    throw StoreError(path.string() + ": " + message);
  }
  sqlite3_busy_timeout(db, 10000);
  sqlite3_extended_result_codes(db, 1);
  return db;
}

std::unique_ptr<RunStore> RunStore::create(const std::filesystem::path& path,
                                           const std::string& config_text,
                                           const std::map<std::string, std::string>& manifest,
                                           const Nsga2State& initial_state, bool overwrite,
                                           const WriterPolicy& policy) {
  std::error_code error;
  if (std::filesystem::exists(path, error)) {
    if (!overwrite) {
      throw StoreError(path.string() +
                       ": a run already exists there (choose another --out, or --overwrite)");
    }
    // Never replace a run that another process is writing.
    std::optional<RunWriter> owner;
    try {
      owner = open(path, RunAccess::kRead)->writer(policy);
    } catch (const StoreError&) {
      // not a readable run: nothing to protect
    }
    if (owner && !owner->stale) {
      throw StoreError(path.string() + ": being written by " + owner->describe() +
                       "; not overwritten");
    }
  }
  // Build the whole file under a temporary name (rollback journal, fully synced), then rename.
  const std::filesystem::path folder = path.parent_path();
  const std::filesystem::path temporary =
      folder / ("." + path.filename().string() + ".creating-" + std::to_string(getpid()));
  for (const char* suffix : {"", "-journal"}) {
    std::filesystem::remove(temporary.string() + suffix, error);
  }
  const auto discard = [&] {
    std::filesystem::remove(temporary, error);
    std::filesystem::remove(temporary.string() + "-journal", error);
  };
  try {
    std::unique_ptr<RunStore> building(
        new RunStore(connect(temporary, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, false),
                     temporary, RunAccess::kWrite));
    building->execute("PRAGMA synchronous=FULL");
    std::map<std::string, std::string> all = manifest;
    all["format"] = kRunFormat;
    all["schema_version"] = std::to_string(kRunSchemaVersion);
    all["config"] = config_text;
    all["created_at"] = nowUtc();
    all["sqlite_version"] = sqlite3_libversion();
    {
      Write write(*building, false);
      building->execute(kSchema);
      building->execute(kWriterSchema);
      for (const auto& [key, value] : all) {
        Statement(building->db_, building->path_, "INSERT INTO manifest (key, value) VALUES (?, ?)")
            .bind(1, key)
            .bind(2, value)
            .step();
      }
      building->insertIndividuals(initial_state.pending);
      building->writeState(initial_state);
      building->insertEvent(EventKind::kStart, 0, "run created");
      building->insertWriter();
      write.commit();
    }
  } catch (const StoreError& e) {
    // Named as the run the user asked for, not the temporary file.
    discard();
    throw StoreError(path.string() + ": cannot create the run file (" + reasonOf(e, temporary) +
                     ")");
  } catch (...) {
    discard();
    throw;
  }
  // A WAL left by an earlier file of that name would be replayed into this one.
  for (const char* suffix : {"-wal", "-shm"}) {
    std::filesystem::remove(path.string() + suffix, error);
  }
  if (overwrite) {
    std::filesystem::rename(temporary, path, error);
  } else if (::link(temporary.c_str(), path.c_str()) == 0) {
    std::filesystem::remove(temporary, error);  // link: never replaces a run made meanwhile
  } else if (errno == EEXIST) {
    discard();
    throw StoreError(path.string() +
                     ": a run already exists there (choose another --out, or --overwrite)");
  } else {
    std::filesystem::rename(temporary, path, error);  // storage without hard links
  }
  if (error) {
    discard();
    throw StoreError(path.string() + ": cannot create the run file (" + error.message() + ")");
  }
  syncFolder(folder);

  std::unique_ptr<RunStore> store(
      new RunStore(connect(path, SQLITE_OPEN_READWRITE, false), path, RunAccess::kWrite));
  store->execute("PRAGMA journal_mode=WAL");
  store->execute("PRAGMA synchronous=NORMAL");
  if (!WrittenHere::claim(path)) {
    store->fail("already being written by this process");
  }
  store->writer_ = true;
  const auto backend = manifest.find("backend");
  store->backend_ = backend == manifest.end() ? std::string() : backend->second;
  store->saved_generation_ = initial_state.generation;
  store->startHeartbeat(policy);
  return store;
}

std::unique_ptr<RunStore> RunStore::open(const std::filesystem::path& path, RunAccess access) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw StoreError(path.string() + ": no such run file");
  }
  const int flags = access == RunAccess::kRead ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
  std::unique_ptr<RunStore> store(new RunStore(connect(path, flags, false), path, access));
  try {
    store->checkReadable();
  } catch (const StoreError&) {
    // A run left in WAL mode on storage this user cannot write cannot make its -shm: with no
    // WAL content to miss, it reads as it is.
    const int code = sqlite3_extended_errcode(store->db_) & 0xff;
    if (access != RunAccess::kRead || (code != SQLITE_CANTOPEN && code != SQLITE_READONLY) ||
        sizeOr0(path.string() + "-wal") != 0) {
      throw;
    }
    store.reset(new RunStore(connect(path, SQLITE_OPEN_READONLY, true), path, access));
    store->checkReadable();
  }
  if (access != RunAccess::kRead) {
    store->checkSound();
  }
  return store;
}

void RunStore::checkReadable() {
  // Is it ours, and a version we read? (A corrupt or foreign file fails here, untouched.)
  std::map<std::string, std::string> values;
  try {
    values = manifest();
  } catch (const StoreError& e) {
    if (std::string(e.what()).find("no such table") != std::string::npos) {
      fail("not a DyRET run (no manifest)");
    }
    fail("not a readable run database (" + reasonOf(e, path_) + ")");
  }
  if (values["format"] != kRunFormat) {
    fail("not a DyRET run (format '" + values["format"].substr(0, 40) + "')");
  }
  const std::string& version_text = values["schema_version"];
  const int version = version_text == "1" ? 1 : version_text == "2" ? 2 : 0;
  if (version == 0 && !version_text.empty() &&
      version_text.find_first_not_of("0123456789") == std::string::npos &&
      version_text.size() < 9 && std::stoi(version_text) > kRunSchemaVersion) {
    fail("written by a newer program (schema " + version_text + ", this program reads " +
         std::to_string(kRunSchemaVersion) + ")");
  }
  if (version == 0) {
    fail("table manifest, field schema_version: bad schema version '" + version_text.substr(0, 20) +
         "'");
  }
  backend_ = values["backend"];
}

void RunStore::checkSound() const {
  Statement check(db_, path_, "PRAGMA quick_check");
  std::string problems;
  while (check.step()) {
    const std::string line = check.text(0);
    if (line != "ok" && problems.size() < 200) {
      problems += (problems.empty() ? "" : "; ") + line;
    }
  }
  if (!problems.empty()) {
    fail("damaged (quick_check: " + problems.substr(0, 200) + "); not written to");
  }
}

bool RunStore::hasTable(const std::string& name) const {
  Statement statement(db_, path_, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  statement.bind(1, name);
  return statement.step();
}

std::optional<RunWriter> RunStore::writer(const WriterPolicy& policy) const {
  if (!hasTable("writer")) {
    return std::nullopt;  // schema 1: written before writers were recorded
  }
  Statement row(db_, path_,
                "SELECT pid, host, process_start, started_at, heartbeat FROM writer WHERE id = 1");
  if (!row.step()) {
    return std::nullopt;
  }
  RunWriter w;
  w.process = {row.integer(0), row.text(1), row.text(2)};
  w.started_at = row.text(3);
  const double heartbeat = row.real(4);
  w.heartbeat_age_s = std::isfinite(heartbeat) ? std::max(0.0, unixSeconds() - heartbeat) : 1e9;
  const ProcessLiveness liveness = processLiveness(w.process);
  w.stale = liveness == ProcessLiveness::kGone || w.heartbeat_age_s > policy.stale_after_s;
  return w;
}

void RunStore::insertWriter() {
  Statement(db_, path_,
            "INSERT OR REPLACE INTO writer (id, pid, host, process_start, started_at, heartbeat, "
            "program) VALUES (1, ?, ?, ?, ?, ?, ?)")
      .bind(1, self_.pid)
      .bind(2, self_.host)
      .bind(3, self_.start)
      .bind(4, nowUtc())
      .bind(5, unixSeconds())
      .bind(6, "dyret " + programVersion())
      .step();
}

void RunStore::becomeWriter(const WriterPolicy& policy) {
  if (access_ != RunAccess::kWrite) {
    fail("not opened for writing");
  }
  if (writer_) {
    return;
  }
  if (!WrittenHere::claim(path_)) {
    fail("already being written by this process (pid " + std::to_string(self_.pid) + " on " +
         self_.host + "); one writer per run");
  }
  try {
    Write write(*this, false);
    execute(kWriterSchema);  // a schema 1 file becomes schema 2
    const std::optional<RunWriter> owner = writer(policy);
    if (owner && !owner->stale && owner->process != self_) {
      fail("being written by " + owner->describe() +
           "; one writer per run (it is taken over once that writer has gone)");
    }
    if (owner && owner->process != self_) {
      insertEvent(EventKind::kTakeover, 0, "took over from " + owner->describe());
    }
    insertWriter();
    execute("INSERT OR REPLACE INTO manifest (key, value) VALUES ('schema_version', '" +
            std::to_string(kRunSchemaVersion) + "')");
    write.commit();
  } catch (...) {
    WrittenHere::release(path_);
    throw;
  }
  execute("PRAGMA journal_mode=WAL");
  execute("PRAGMA synchronous=NORMAL");
  writer_ = true;
  startHeartbeat(policy);
}

void RunStore::startHeartbeat(const WriterPolicy& policy) {
  const auto period =
      std::chrono::duration<double>(std::clamp(policy.stale_after_s / 6.0, 0.05, 5.0));
  heartbeat_ = std::thread([this, period] {
    std::unique_lock lock(heartbeat_mutex_);
    while (!heartbeat_wake_.wait_for(lock, period, [this] { return heartbeat_stop_; })) {
      lock.unlock();
      heartbeat();
      lock.lock();
    }
  });
}

void RunStore::heartbeat() {
  try {
    Write write(*this);
    (*statements_)("UPDATE writer SET heartbeat = ? WHERE id = 1").bind(1, unixSeconds()).step();
    write.commit(false);
  } catch (const std::exception&) {
    // Busy or taken over: the next evaluation's write reports it.
  }
}

void RunStore::stopWriting() noexcept {
  if (heartbeat_.joinable()) {
    {
      std::lock_guard lock(heartbeat_mutex_);
      heartbeat_stop_ = true;
    }
    heartbeat_wake_.notify_all();
    heartbeat_.join();
  }
  if (!writer_) {
    return;
  }
  writer_ = false;
  WrittenHere::release(path_);
  try {
    std::lock_guard lock(write_mutex_);
    Transaction transaction(db_, path_);
    Statement(db_, path_,
              "DELETE FROM writer WHERE id = 1 AND pid = ? AND host = ? AND process_start = ?")
        .bind(1, self_.pid)
        .bind(2, self_.host)
        .bind(3, self_.start)
        .step();
    transaction.commit();
    // Leave WAL: a run that nobody writes is one plain file, readable from read-only storage.
    // (While a reader has it open this fails and the file stays in WAL mode.)
    sqlite3_exec(db_, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
  } catch (const std::exception&) {
    // The next writer finds this process gone and takes over.
  }
}

void RunStore::insertIndividuals(const std::vector<Individual>& individuals) {
  for (const Individual& ind : individuals) {
    (*statements_)(
        "INSERT OR REPLACE INTO individuals (id, generation, genes, parents, created_at) "
        "VALUES (?, ?, ?, ?, ?)")
        .bind(1, ind.id)
        .bind(2, ind.generation)
        .bind(3, numbersToJson(ind.genes))
        .bind(4, idsToJson(ind.parents))
        .bind(5, nowUtc())
        .step();
  }
}

void RunStore::insertEvent(EventKind kind, std::int64_t individual_id, const std::string& message) {
  (*statements_)("INSERT INTO events (at, kind, individual_id, message) VALUES (?, ?, ?, ?)")
      .bind(1, nowUtc())
      .bind(2, std::string(eventKindName(kind)))
      .bind(3, individual_id)
      .bind(4, message)
      .step();
}

void RunStore::flush() {
  if (group_ && group_thread_ == std::this_thread::get_id()) {
    std::unique_ptr<Write> group = std::move(group_);
    group_steps_ = 0;
    group->commit();
  }
}

void RunStore::recordStep(const RunStep& step) {
  // The steps of a group are the same writes as one by one, with one COMMIT for them all.
  std::unique_ptr<Write> held;
  if (group_ && group_thread_ == std::this_thread::get_id()) {
    held = std::move(group_);
  } else {
    held = std::make_unique<Write>(*this);
  }
  Write& write = *held;
  insertIndividuals(step.created);
  (*statements_)(
      "INSERT INTO evaluations (individual_id, kind, attempt, status, reason, disposition, "
      "objectives, measurements, backend, environment, noise_seed, wall_s, finished_at) "
      "VALUES (?, 'evolution', ?, ?, ?, ?, ?, ?, ?, '{}', ?, ?, ?)")
      .bind(1, step.individual.id)
      .bind(2, step.request.attempt)
      .bind(3, std::string(statusName(step.outcome.status)))
      .bind(4, step.outcome.reason)
      .bind(5, std::string(dispositionName(step.disposition)))
      .bind(6, numbersToJson(step.outcome.objectives))
      .bind(7, measurementsToJson(step.outcome.measurements))
      .bind(8, backend_)
      .bind(9, static_cast<std::int64_t>(step.request.noise_seed & 0x7fffffffffffffffULL))
      .bind(10, step.outcome.wall_s)
      .bind(11, nowUtc())
      .step();
  if (!step.outcome.samples.empty()) {
    // Raw samples as packed floats, one row per evaluation.
    Statement insert(db_, path_,
                     "INSERT INTO samples (evaluation_id, data) VALUES (last_insert_rowid(), ?)");
    insert.bindBlob(1, step.outcome.samples.data(),
                    step.outcome.samples.size() * sizeof(SensorSample));
    insert.step();
  }
  if (step.completed) {
    (*statements_)(
        "INSERT OR REPLACE INTO generations (idx, evaluations, hypervolume, population) "
        "VALUES (?, ?, ?, ?)")
        .bind(1, step.completed->index)
        .bind(2, step.completed->evaluations)
        .bind(3, step.completed->hypervolume)
        .bind(4, idsToJson(step.completed->population))
        .step();
  }
  // In between, the state after an evaluation is the saved one plus the generation's told
  // evaluations (latestState() replays them); a redraw or a new generation is saved whole.
  const bool save_state =
      step.disposition == Disposition::kDiscarded || step.state.generation != saved_generation_;
  if (save_state) {
    writeState(step.state);
  }
  for (const RunEvent& event : step.events) {
    insertEvent(event.kind, event.individual_id, event.message);
  }
  if (step.more_waiting && ++group_steps_ < kMaxStepsPerCommit) {
    group_ = std::move(held);  // committed with the step that follows, or by flush()
    group_thread_ = std::this_thread::get_id();
  } else {
    group_steps_ = 0;
    write.commit();
  }
  if (save_state) {
    saved_generation_ = step.state.generation;
  }
}

void RunStore::writeState(const Nsga2State& state) {
  (*statements_)("INSERT OR REPLACE INTO algorithm_state (id, generation, state) VALUES (1, ?, ?)")
      .bind(1, state.generation)
      .bind(2, nsga2StateToJson(state))
      .step();
}

void RunStore::repair(const std::vector<Individual>& individuals,
                      const std::optional<CompletedGeneration>& generation,
                      const std::string& message) {
  flush();  // a group this thread holds holds the write mutex too
  Write write(*this);
  insertIndividuals(individuals);
  if (generation) {
    Statement(db_, path_,
              "INSERT INTO generations (idx, evaluations, hypervolume, population) "
              "VALUES (?, ?, ?, ?)")
        .bind(1, generation->index)
        .bind(2, generation->evaluations)
        .bind(3, generation->hypervolume)
        .bind(4, idsToJson(generation->population))
        .step();
  }
  insertEvent(EventKind::kRepair, 0, message);
  write.commit();
}

void RunStore::recordEvent(EventKind kind, std::int64_t individual_id, const std::string& message) {
  flush();  // a group this thread holds holds the write mutex too
  Write write(*this, access_ != RunAccess::kAnnotate);
  insertEvent(kind, individual_id, message);
  write.commit();
}

void RunStore::recordReevaluation(std::int64_t individual_id, const EvaluationOutcome& outcome,
                                  const std::string& environment_json, const std::string& backend) {
  flush();  // a group this thread holds holds the write mutex too
  Write write(*this, access_ != RunAccess::kAnnotate);
  (*statements_)(
      "INSERT INTO evaluations (individual_id, kind, attempt, status, reason, disposition, "
      "objectives, measurements, backend, environment, noise_seed, wall_s, finished_at) "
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
  write.commit();
}

std::map<std::string, std::string> RunStore::manifest() const {
  std::map<std::string, std::string> values;
  Statement statement(db_, path_, "SELECT key, value FROM manifest");
  while (statement.step()) {
    values[statement.text(0)] = statement.text(1);
  }
  return values;
}

std::string RunStore::configText() const {
  return manifest()["config"];
}

std::optional<Nsga2State> RunStore::latestState(
    const std::vector<StoredEvaluation>& evaluations) const {
  Statement statement(db_, path_, "SELECT state FROM algorithm_state WHERE id = 1");
  if (!statement.step()) {
    return std::nullopt;
  }
  Nsga2State state;
  try {
    state = nsga2StateFromJson(statement.text(0));
  } catch (const StoreError& e) {
    fail(std::string("table algorithm_state, field state: ") + e.what());
  }
  // Replay the evaluations told since the state was saved (telling does not draw random
  // numbers until a generation completes, and a completed generation is always saved).
  std::map<std::int64_t, Individual*> untold;
  for (Individual& ind : state.pending) {
    if (!ind.evaluated) {
      untold[ind.id] = &ind;
    }
  }
  const auto manifest_values = manifest();
  const auto worst_text = manifest_values.find("worst_objectives");
  const std::vector<double> worst = parsed(
      *this, "manifest", 0, "worst_objectives",
      worst_text == manifest_values.end() ? std::string() : worst_text->second, numbersFromJson);
  for (const StoredEvaluation& e : evaluations) {
    const auto it = untold.find(e.individual_id);
    if (!e.told() || it == untold.end()) {
      continue;
    }
    {
      it->second->objectives = e.disposition == Disposition::kTold ? e.objectives : worst;
      it->second->evaluated = true;
      untold.erase(it);
    }
  }
  return state;
}

namespace {

StoredIndividual individualFrom(const RunStore& store, const Statement& row) {
  const std::int64_t id = row.integer(0);
  return {id, static_cast<int>(row.integer(1)),
          parsed(store, "individuals", id, "genes", row.text(2), numbersFromJson),
          parsed(store, "individuals", id, "parents", row.text(3), idsFromJson)};
}

}  // namespace

std::vector<StoredIndividual> RunStore::individuals() const {
  std::vector<StoredIndividual> out;
  Statement statement(db_, path_,
                      "SELECT id, generation, genes, parents FROM individuals ORDER BY id");
  while (statement.step()) {
    out.push_back(individualFrom(*this, statement));
  }
  return out;
}

std::optional<StoredIndividual> RunStore::individual(std::int64_t id) const {
  Statement statement(db_, path_,
                      "SELECT id, generation, genes, parents FROM individuals WHERE id = ?");
  statement.bind(1, id);
  if (!statement.step()) {
    return std::nullopt;
  }
  return individualFrom(*this, statement);
}

std::vector<StoredEvaluation> RunStore::evaluations() const {
  std::vector<StoredEvaluation> out;
  Statement statement(
      db_, path_,
      "SELECT id, individual_id, kind, attempt, status, reason, disposition, objectives, "
      "measurements, backend, environment, wall_s, finished_at FROM evaluations ORDER BY id");
  while (statement.step()) {
    StoredEvaluation e;
    e.id = statement.integer(0);
    e.individual_id = statement.integer(1);
    const std::string kind = statement.text(2);
    const std::string disposition = statement.text(6);
    if (kind == "reevaluation" && disposition == "sample") {
      e.kind = EvaluationKind::kReevaluation;
    } else if (const auto d = dispositionNamed(disposition); kind == "evolution" && d) {
      e.disposition = *d;
    } else {
      fail("table evaluations, row " + std::to_string(e.id) + ", field kind/disposition: '" +
           excerpt(kind, 20) + "'/'" + excerpt(disposition, 20) + "' is not an evaluation's");
    }
    e.attempt = static_cast<int>(statement.integer(3));
    e.status = statement.text(4);
    e.reason = statement.text(5);
    e.objectives =
        parsed(*this, "evaluations", e.id, "objectives", statement.text(7), numbersFromJson);
    e.measurements =
        parsed(*this, "evaluations", e.id, "measurements", statement.text(8), measurementsFromJson);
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
      db_, path_, "SELECT idx, evaluations, hypervolume, population FROM generations ORDER BY idx");
  while (statement.step()) {
    const std::int64_t index = statement.integer(0);
    out.push_back(
        {static_cast<int>(index), statement.integer(1), statement.real(2),
         parsed(*this, "generations", index, "population", statement.text(3), idsFromJson)});
  }
  return out;
}

std::vector<SensorSample> RunStore::samples(std::int64_t evaluation_id) const {
  Statement statement(db_, path_, "SELECT data FROM samples WHERE evaluation_id = ?");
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
  Statement statement(db_, path_,
                      "SELECT id, at, kind, individual_id, message FROM events ORDER BY id");
  while (statement.step()) {
    out.push_back({statement.integer(0), statement.text(1), statement.text(2), statement.integer(3),
                   statement.text(4)});
  }
  return out;
}

}  // namespace dyret
