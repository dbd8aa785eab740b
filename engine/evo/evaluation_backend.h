#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/eval/evaluation.h"
#include "engine/evo/experiment.h"

namespace dyret {

/// One evaluation to make.
struct EvaluationRequest {
  std::int64_t individual_id{0};
  int attempt{1};
  std::vector<double> genes;
  std::uint64_t noise_seed{1};
};

/// What a backend reports for one evaluation.
struct EvaluationOutcome {
  EvaluationStatus status{EvaluationStatus::kOk};
  std::string reason;
  std::vector<double> objectives;              ///< in the experiment's objective order
  std::map<std::string, double> measurements;  ///< raw figures (distance, energy, ...)
  std::vector<SensorSample> samples;           ///< raw sensor samples, when the run keeps them
  double wall_s{0.0};
};

/// Reports one finished evaluation; returns whether to go on.
using EvaluationDone = std::function<bool(std::size_t, const EvaluationOutcome&)>;

/// Whatever evaluates candidates: a test function, the simulation, (later) the robot.
class EvaluationBackend {
 public:
  virtual ~EvaluationBackend() = default;
  virtual std::string name() const = 0;
  /// Changing leg lengths takes minutes (hardware): order evaluations to keep changes small.
  virtual bool reconfigurationIsSlow() const { return false; }
  /// Evaluates the requests; `done(i, outcome)` is called once per request as it finishes, from
  /// any thread (calls do not overlap). When it returns false no further evaluation is started
  /// (those in flight still finish and are reported).
  virtual void evaluate(const std::vector<EvaluationRequest>& requests,
                        const EvaluationDone& done) = 0;
  /// Asked from within `done`: another outcome has already arrived and is reported next (rank
  /// 0 of a busy MPI job), so the run may commit them together.
  virtual bool moreOutcomesWaiting() const { return false; }
};

/// The backend of an experiment: a test problem, or DyRET in simulation on `threads` threads.
std::unique_ptr<EvaluationBackend> makeSimulationBackend(const ExperimentConfig& config,
                                                         const RobotModel& model);

/// Objective values of a simulated evaluation in the experiment's order (a missing cost of
/// transport counts as the reference's worst value).
std::vector<double> dyretObjectives(const EvaluationResult& result, const ExperimentConfig& config);

/// What any DyRET backend reports of a result: status, reason, objectives and the raw figures.
EvaluationOutcome dyretOutcome(const EvaluationResult& result, const ExperimentConfig& config);

}  // namespace dyret
