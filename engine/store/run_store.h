// engine/store: one SQLite file per run (WAL): manifest, individuals, evaluations, events,
// generations and the algorithm state, each write one transaction; the only SQLite user.
// Depends on core/, evo/, io/ (JSON columns).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/evo/evolution_run.h"

struct sqlite3;

namespace dyret {

inline constexpr const char* kRunFormat = "dyret-run";
inline constexpr int kRunSchemaVersion = 1;

struct StoredIndividual {
  std::int64_t id{0};
  int generation{0};
  std::vector<double> genes;
  std::vector<std::int64_t> parents;
};

struct StoredEvaluation {
  std::int64_t id{0};
  std::int64_t individual_id{0};
  std::string kind;  ///< "evolution" or "reevaluation"
  int attempt{1};
  std::string status;
  std::string reason;
  std::string disposition;
  std::vector<double> objectives;
  std::map<std::string, double> measurements;
  std::string backend;
  std::string environment;  ///< JSON: surface, voltage, ... for re-evaluations
  double wall_s{0.0};
  std::string finished_at;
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

/// A run's SQLite database. Writers append; readers (the GUI, `report`) may read while a CLI
/// writes. Corrupt, truncated, foreign or newer files are refused with a StoreError and are
/// never written to.
class RunStore : public RunRecorder {
 public:
  /// Creates a new run file. @throws StoreError when it exists (unless `overwrite`).
  static std::unique_ptr<RunStore> create(const std::filesystem::path& path,
                                          const std::string& config_text,
                                          const std::map<std::string, std::string>& manifest,
                                          bool overwrite);
  /// Opens an existing run. @throws StoreError naming the file and the reason.
  static std::unique_ptr<RunStore> open(const std::filesystem::path& path, bool read_only);
  ~RunStore() override;

  // RunRecorder
  void recordIndividuals(const std::vector<Individual>& individuals) override;
  void recordEvaluation(const Individual& individual, const EvaluationRequest& request,
                        const EvaluationOutcome& outcome, Disposition disposition,
                        const Nsga2State& state) override;
  void recordGeneration(int index, std::int64_t evaluations, double hypervolume,
                        const std::vector<Individual>& population) override;
  void recordEvent(const std::string& kind, std::int64_t individual_id,
                   const std::string& message) override;

  /// Saves the whole algorithm state. recordEvaluation() calls it whenever the state changes
  /// beyond the evaluation itself (a completed generation, a redraw); in between, the state after
  /// each evaluation is the saved state plus that generation's told evaluations, which
  /// latestState() replays.
  void saveState(const Nsga2State& state);

  /// A re-evaluation sample of an individual (not part of the evolution).
  void recordReevaluation(std::int64_t individual_id, const EvaluationOutcome& outcome,
                          const std::string& environment_json, const std::string& backend);

  std::string configText() const;
  std::map<std::string, std::string> manifest() const;
  /// The algorithm as it was after the last recorded evaluation.
  std::optional<Nsga2State> latestState() const;
  std::vector<StoredIndividual> individuals() const;
  std::optional<StoredIndividual> individual(std::int64_t id) const;
  std::vector<StoredEvaluation> evaluations() const;
  std::vector<StoredGeneration> generations() const;
  std::vector<StoredEvent> events() const;
  /// Raw sensor samples kept with an evaluation (empty when the run does not keep them).
  std::vector<SensorSample> samples(std::int64_t evaluation_id) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  RunStore(sqlite3* db, std::filesystem::path path);
  void execute(const std::string& sql) const;
  void writeState(const Nsga2State& state);
  [[noreturn]] void fail(const std::string& what) const;

  sqlite3* db_;
  std::filesystem::path path_;
  std::string backend_;
  int saved_generation_{-1};
};

}  // namespace dyret
