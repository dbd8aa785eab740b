#include "engine/evo/evaluation_backend.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/parallel_for.h"
#include "engine/eval/cross_engine.h"
#include "engine/evo/test_problems.h"

namespace dyret {

std::vector<double> dyretObjectives(const EvaluationResult& result,
                                    const ExperimentConfig& config) {
  const auto specs = config.resolvedObjectives();
  const auto worst = config.resolvedReference();
  std::vector<double> values;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].name == "speed") {
      values.push_back(result.speed_m_per_min);
    } else if (specs[i].name == "stability") {
      values.push_back(result.stability);
    } else if (specs[i].name == "engine_disagreement") {
      values.push_back(result.engine_disagreement.value_or(worst[i]));
    } else {
      values.push_back(result.cost_of_transport.value_or(worst[i]));
    }
  }
  return values;
}

EvaluationOutcome dyretOutcome(const EvaluationResult& result, const ExperimentConfig& config) {
  EvaluationOutcome outcome;
  outcome.status = result.status;
  outcome.reason = result.reason;
  outcome.objectives = dyretObjectives(result, config);
  outcome.measurements = {{"speed_m_per_min", result.speed_m_per_min},
                          {"stability", result.stability},
                          {"distance_m", result.distance_m},
                          {"duration_s", result.duration_s},
                          {"energy_j", result.energy_j},
                          {"max_tilt_rad", result.max_tilt_rad}};
  if (result.cost_of_transport) {
    outcome.measurements["cost_of_transport"] = *result.cost_of_transport;
  }
  if (result.skipped_periods > 0) {
    outcome.measurements["skipped_periods"] = result.skipped_periods;
  }
  if (result.terrain_roughness_mse_mm2) {
    outcome.measurements["terrain_roughness_mse_mm2"] = *result.terrain_roughness_mse_mm2;
  }
  if (result.terrain_hardness) {
    outcome.measurements["terrain_hardness"] = *result.terrain_hardness;
  }
  if (result.engine_disagreement) {
    outcome.measurements["engine_disagreement"] = *result.engine_disagreement;
  }
  return outcome;
}

namespace {

/// Runs `work(i)` for every request on a pool of threads, reporting each as it finishes (the
/// reports never overlap), until a report says stop.
void runPool(std::size_t count, int threads,
             const std::function<EvaluationOutcome(std::size_t)>& work,
             const EvaluationDone& done) {
  std::mutex report;
  std::atomic<bool> halt{false};
  parallelFor(
      count, threads,
      [&](std::size_t i) {
        const EvaluationOutcome outcome = work(i);
        std::lock_guard lock(report);
        if (!done(i, outcome)) {
          halt = true;
        }
      },
      &halt);
}

class TestProblemBackend : public EvaluationBackend {
 public:
  explicit TestProblemBackend(const ExperimentConfig& config)
      : problem_(*TestProblem::named(config.problem, config.genes)) {}
  std::string name() const override { return "function:" + problem_.name(); }
  void evaluate(const std::vector<EvaluationRequest>& requests,
                const EvaluationDone& done) override {
    runPool(
        requests.size(), 1,
        [&](std::size_t i) {
          EvaluationOutcome outcome;
          outcome.objectives = problem_.evaluate(requests[i].genes);
          return outcome;
        },
        done);
  }

 private:
  TestProblem problem_;
};

class SimulationBackend : public EvaluationBackend {
 public:
  SimulationBackend(const ExperimentConfig& config, const RobotModel& model)
      : config_(config), model_(model) {
    const auto protocol = findProtocol(config.protocol);
    if (!protocol) {
      throw ConfigError("protocol: unknown protocol '" + config.protocol + "'");
    }
    protocol_ = *protocol;
    environment_ = environmentOf(config);
  }
  /// The walk, and where the experiment asks for it the same walk in the other engine: its
  /// disagreement is an objective, and beyond max_engine_disagreement the gait is invalid.
  EvaluationResult walk(const Candidate& candidate, std::uint64_t noise_seed) const {
    EvaluationResult result =
        evaluateInSimulation(model_, candidate, protocol_, environment_, noise_seed);
    if (!config_.walksInBothEngines() || result.status == EvaluationStatus::kInvalid) {
      return result;
    }
    EvaluationEnvironment other = environment_;
    other.sim.physics = environment_.sim.physics == PhysicsEngine::kBullet
                            ? PhysicsEngine::kMujoco
                            : PhysicsEngine::kBullet;
    const EvaluationResult there =
        evaluateInSimulation(model_, candidate, protocol_, other, noise_seed);
    const double disagreement = engineDisagreement(result, there);
    result.engine_disagreement = disagreement;
    result.wall_s += there.wall_s;
    if (disagreement > config_.max_engine_disagreement) {
      result.status = EvaluationStatus::kInvalid;
      result.reason = "the physics engines disagree: " + formatFixed(100 * disagreement, 1) +
                      " % apart in speed (at most " +
                      formatFixed(100 * config_.max_engine_disagreement, 1) + " %)";
    }
    return result;
  }
  std::string name() const override { return "simulation"; }
  void evaluate(const std::vector<EvaluationRequest>& requests,
                const EvaluationDone& done) override {
    runPool(
        requests.size(), config_.threads,
        [&](std::size_t i) {
          const Candidate candidate = config_.genome.decode(requests[i].genes);
          const EvaluationResult result = walk(candidate, requests[i].noise_seed);
          EvaluationOutcome outcome = dyretOutcome(result, config_);
          outcome.wall_s = result.wall_s;
          outcome.samples = result.samples;
          outcome.measurements["sim_steps"] = double(result.sim_steps);
          return outcome;
        },
        done);
  }

 private:
  ExperimentConfig config_;
  const RobotModel& model_;
  EvaluationProtocol protocol_;
  EvaluationEnvironment environment_;
};

}  // namespace

std::unique_ptr<EvaluationBackend> makeSimulationBackend(const ExperimentConfig& config,
                                                         const RobotModel& model) {
  if (config.isTestProblem()) {
    return std::make_unique<TestProblemBackend>(config);
  }
  return std::make_unique<SimulationBackend>(config, model);
}

}  // namespace dyret
