#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "engine/evo/evaluation_backend.h"
#include "engine/evo/evolution_run.h"
#include "engine/evo/experiment.h"
#include "engine/model/robot_model.h"
#include "engine/store/run_store.h"

namespace dyret {

/// A run being written: its file, its config, the robot, the backend and the loop, wired.
struct RunSession {
  std::unique_ptr<RunStore> store;
  ExperimentConfig config;
  std::unique_ptr<RobotModel> model;
  std::unique_ptr<EvaluationBackend> backend;
  std::unique_ptr<EvolutionRun> run;
  std::vector<std::int64_t> resumed_in_flight;  ///< untold individuals found when resuming
};

/// Makes the backend that evaluates a run's candidates; empty: the simulation (or the test
/// problem). The robot's supervised backend comes from here.
using BackendFactory = std::function<std::unique_ptr<EvaluationBackend>(
    const ExperimentConfig& config, const RobotModel& model)>;

/// Creates a run file and the loop at its first evaluation.
/// @throws StoreError (file exists, cannot write), ModelError, ConfigError
std::unique_ptr<RunSession> startRun(const std::filesystem::path& path,
                                     const ExperimentConfig& config, const std::string& config_text,
                                     bool overwrite, const BackendFactory& backend = {},
                                     const WriterPolicy& policy = {});

/// Reopens a run where it stopped: the saved algorithm state, the evaluations already made.
/// The file is checked whole (quick_check, every row and the state against the config) before
/// this process becomes its writer; what an older version's interrupted write left out is
/// written back.
/// @param threads overrides the config's thread count (results do not depend on it)
/// @throws StoreError naming the file, table and field; or the process writing it
std::unique_ptr<RunSession> resumeRun(const std::filesystem::path& path,
                                      std::optional<int> threads = {},
                                      const BackendFactory& backend = {},
                                      const WriterPolicy& policy = {});

/// How a run session ended.
struct RunEnding {
  bool finished{false};
  std::string why;  ///< why it stopped before the end ("" when finished)
};

/// Runs a session until its last generation or a stop, and records how it ended: a "finish"
/// event, or a "pause" with the reason. A stop is the flag (`stopped_by` says whose) or a
/// backend's EvaluationStopped (its message says why); either way no further evaluation starts
/// and the run stays resumable.
RunEnding runToTheEnd(RunSession& session, const std::atomic<bool>* stop,
                      const std::function<void(const RunProgress&)>& progress,
                      const std::string& stopped_by);

/// The config a run was made with (its text, then the seed and threads it ran with).
ExperimentConfig runConfig(const RunStore& store);

}  // namespace dyret
