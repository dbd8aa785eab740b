// engine/store: one SQLite file per run: manifest, individuals, evaluations, events,
// generations, the algorithm state and its writer; the only SQLite user.
// Depends on core/, evo/, io/ (JSON columns).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/process_identity.h"
#include "engine/evo/evolution_run.h"

struct sqlite3;

namespace dyret {

inline constexpr const char* kRunFormat = "dyret-run";
/// 2: the writer table (one writer per run). Version 1 files are read, and migrated when written.
inline constexpr int kRunSchemaVersion = 2;

struct StoredIndividual {
  std::int64_t id{0};
  int generation{0};
  std::vector<double> genes;
  std::vector<std::int64_t> parents;
};

enum class EvaluationKind {
  kEvolution,    ///< made by the evolution, with a disposition
  kReevaluation  ///< a sample taken afterwards (disposition "sample" in the file, kTold here)
};

struct StoredEvaluation {
  std::int64_t id{0};
  std::int64_t individual_id{0};
  EvaluationKind kind{EvaluationKind::kEvolution};
  int attempt{1};
  std::string status;
  std::string reason;
  Disposition disposition{Disposition::kTold};
  std::vector<double> objectives;
  std::map<std::string, double> measurements;
  std::string backend;
  std::string environment;  ///< JSON: surface, voltage, ... for re-evaluations
  double wall_s{0.0};
  std::string finished_at;
  /// Counts in the evolution: told, or scored as the worst.
  bool told() const {
    return kind == EvaluationKind::kEvolution &&
           (disposition == Disposition::kTold || disposition == Disposition::kScoredWorst);
  }
};

struct StoredGeneration {
  int index{0};
  std::int64_t evaluations{0};
  double hypervolume{0.0};
  std::vector<std::int64_t> population;
};

struct StoredEvent {
  std::int64_t id{0};
  std::string at;
  std::string kind;
  std::int64_t individual_id{0};
  std::string message;
};

/// How a run file is opened.
enum class RunAccess {
  kRead,      ///< reports, the workbench: never writes
  kAnnotate,  ///< notes and re-evaluations: appends beside whoever writes the run
  kWrite,     ///< evolve and resume: writes once becomeWriter() made this process its only writer
};

/// When another process's claim on a run counts as abandoned.
struct WriterPolicy {
  /// A writer on another host (or one whose process cannot be checked) that has not written a
  /// heartbeat for this long has gone; on this host a dead process has gone at once.
  double stale_after_s{60.0};
};

/// The process that writes a run.
struct RunWriter {
  ProcessIdentity process;
  std::string started_at;
  double heartbeat_age_s{0.0};  ///< since its last heartbeat
  bool stale{false};            ///< gone (by the policy): another process may take over
  std::string describe() const;
};

/// A run's SQLite database (WAL while written; a run left alone is a plain file, readable from
/// read-only storage). One process writes a run at a time (an owner record with a heartbeat, taken
/// in a transaction and checked in every write); any number may read it meanwhile. Everything
/// that belongs together is one transaction. Corrupt, truncated, foreign or newer files are
/// refused with a StoreError naming the file and are never written to.
class RunStore : public RunRecorder {
 public:
  /// Creates a new run file holding the manifest, the initial individuals and algorithm state,
  /// and this process as its writer. It is built under a temporary name and renamed into place
  /// whole, so a kill while creating leaves no run file.
  /// @throws StoreError when it exists (unless `overwrite`, and then not while another process
  /// writes it)
  static std::unique_ptr<RunStore> create(const std::filesystem::path& path,
                                          const std::string& config_text,
                                          const std::map<std::string, std::string>& manifest,
                                          const Nsga2State& initial_state, bool overwrite,
                                          const WriterPolicy& policy = {});
  /// Opens an existing run; for writing only after PRAGMA quick_check found it sound.
  /// @throws StoreError naming the file and the reason
  static std::unique_ptr<RunStore> open(const std::filesystem::path& path, RunAccess access);
  ~RunStore() override;
  RunStore(const RunStore&) = delete;
  RunStore& operator=(const RunStore&) = delete;

  /// Makes this process the run's only writer (an open kWrite store writes nothing before).
  /// A stale writer is taken over, with a "takeover" event.
  /// @throws StoreError naming the live writer
  void becomeWriter(const WriterPolicy& policy = {});
  /// The process writing the run, if any (a stale one included, marked so).
  std::optional<RunWriter> writer(const WriterPolicy& policy = {}) const;

  // RunRecorder
  /// One transaction per step, or one for steps that arrived together (at most
  /// kMaxStepsPerCommit), committed with the last of them or by flush().
  void recordStep(const RunStep& step) override;
  void recordEvent(EventKind kind, std::int64_t individual_id,
                   const std::string& message) override;
  void flush() override;
  static constexpr int kMaxStepsPerCommit = 32;

  /// Writes what a kill between the transactions of an older version left out (individuals of
  /// the saved state, the generation it completed), with a "repair" event, in one transaction.
  void repair(const std::vector<Individual>& individuals,
              const std::optional<CompletedGeneration>& generation, const std::string& message);
  /// A re-evaluation sample of an individual (not part of the evolution).
  void recordReevaluation(std::int64_t individual_id, const EvaluationOutcome& outcome,
                          const std::string& environment_json, const std::string& backend);

  std::string configText() const;
  std::map<std::string, std::string> manifest() const;
  /// The algorithm as it was after the last recorded evaluation: the saved state and the
  /// evaluations told since (`evaluations`: this run's, as evaluations() reads them).
  std::optional<Nsga2State> latestState(const std::vector<StoredEvaluation>& evaluations) const;
  std::vector<StoredIndividual> individuals() const;
  std::optional<StoredIndividual> individual(std::int64_t id) const;
  std::vector<StoredEvaluation> evaluations() const;
  std::vector<StoredGeneration> generations() const;
  std::vector<StoredEvent> events() const;
  /// Raw sensor samples kept with an evaluation (empty when the run does not keep them).
  std::vector<SensorSample> samples(std::int64_t evaluation_id) const;
  const std::filesystem::path& path() const { return path_; }
  /// "PATH: what": every store message names the run file.
  [[noreturn]] void fail(const std::string& what) const;

  class StatementCache;  ///< the writes' prepared statements (run_store.cpp)

 private:
  class Write;
  RunStore(sqlite3* db, std::filesystem::path path, RunAccess access);
  static sqlite3* connect(const std::filesystem::path& path, int flags, bool immutable);
  void execute(const std::string& sql) const;
  void checkReadable();
  void checkSound() const;
  void writeState(const Nsga2State& state);
  void insertIndividuals(const std::vector<Individual>& individuals);
  void insertEvent(EventKind kind, std::int64_t individual_id,
                   const std::string& message);
  void insertWriter();
  void startHeartbeat(const WriterPolicy& policy);
  void heartbeat();
  void stopWriting() noexcept;
  bool hasTable(const std::string& name) const;

  sqlite3* db_;
  std::filesystem::path path_;
  RunAccess access_;
  ProcessIdentity self_;
  bool writer_{false};
  std::string backend_;
  int saved_generation_{-1};
  mutable std::mutex write_mutex_;  ///< one transaction at a time on this connection
  std::thread heartbeat_;
  std::mutex heartbeat_mutex_;
  std::condition_variable heartbeat_wake_;
  bool heartbeat_stop_{false};
  std::unique_ptr<StatementCache> statements_;  ///< used under write_mutex_ only
  /// The open transaction of steps that arrived together, with the thread that holds it (and
  /// the write mutex with it) and how many steps it holds.
  std::unique_ptr<Write> group_;
  std::thread::id group_thread_;
  int group_steps_{0};
};

}  // namespace dyret
