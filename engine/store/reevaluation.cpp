#include "engine/store/reevaluation.h"

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/eval/environment_fields.h"
#include "engine/io/calibration_file.h"
#include "engine/io/json_reports.h"
#include "engine/model/urdf_loader.h"
#include "engine/store/run_session.h"

namespace dyret {

std::vector<std::vector<double>> Reevaluation::samples() const {
  std::vector<std::vector<double>> out(objectives.size());
  for (const EvaluationOutcome& outcome : outcomes) {
    for (std::size_t k = 0; k < objectives.size() && k < outcome.objectives.size(); ++k) {
      out[k].push_back(outcome.objectives[k]);
    }
  }
  return out;
}

namespace {

/// What a request walks in: the run's environment with the request's changes, checked; no walk
/// and no robot model yet.
Reevaluation describe(const RunStore& store, const ReevaluationRequest& request,
                      const ExperimentConfig& config) {
  const std::string run = store.path().string();
  if (config.isTestProblem()) {
    throw ConfigError(run + ": re-evaluation is for DyRET runs (a " + config.problem +
                      " run is exact)");
  }
  if (!store.individual(request.individual)) {
    throw ConfigError("--individual: run " + run + " has no individual " +
                      std::to_string(request.individual));
  }
  Reevaluation result;
  // The calibration goes on last, onto the surface walked (maybe another than the run's).
  ExperimentConfig uncalibrated = config;
  uncalibrated.calibration.reset();
  result.environment = environmentOf(uncalibrated);
  result.environment.keep_samples = false;  // a re-evaluation keeps only its figures
  if (request.deterministic) {
    result.environment.noise.enabled = false;
  }
  result.environment.surface = request.surface.value_or(config.surface);
  result.environment.voltage_v = request.voltage_v.value_or(config.voltage_v);
  result.environment.sim.physics = request.physics.value_or(config.physics);
  if (const auto& calibration = request.calibration ? request.calibration : config.calibration) {
    checkCalibrationRobot(*calibration, config.robot.name, "--calibration");
    applyCalibration(*calibration, result.environment);
    result.calibration = calibration;
  }
  const auto& voltage = environmentField("voltage_v");
  if (!(result.environment.voltage_v >= voltage.min &&
        result.environment.voltage_v <= voltage.max)) {
    throw ConfigError("--voltage: " + formatNumber(result.environment.voltage_v) + " is outside [" +
                      formatNumber(voltage.min) + ", " + formatNumber(voltage.max) + "] " +
                      voltage.unit);
  }
  result.protocol = request.protocol.empty() ? config.protocol : request.protocol;
  const auto protocol = findProtocol(result.protocol);
  if (!protocol) {
    throw ConfigError("--protocol: '" + excerpt(result.protocol) + "' is not p1, p3, p4 or final");
  }
  result.environment_json = environmentJson(result.environment, result.protocol);
  result.objectives = config.resolvedObjectives();
  return result;
}

}  // namespace

std::string reevaluationEnvironment(const RunStore& store, const ReevaluationRequest& request) {
  return describe(store, request, runConfig(store)).environment_json;
}

Reevaluation reevaluate(RunStore& store, const ReevaluationRequest& request) {
  const ExperimentConfig config = runConfig(store);
  Reevaluation result = describe(store, request, config);
  const auto individual = store.individual(request.individual);
  const auto protocol = findProtocol(result.protocol);  // checked by describe()
  const RobotModel model = loadRobotModel(config.robot.urdfPath());
  const Candidate candidate = config.genome.decode(individual->genes);
  const std::string& environment = result.environment_json;
  for (int i = request.first; i < request.first + request.times; ++i) {
    const EvaluationResult walked =
        evaluateInSimulation(model, candidate, *protocol, result.environment,
                             1000003ULL * (i + 1) + static_cast<std::uint64_t>(request.individual));
    EvaluationOutcome outcome = dyretOutcome(walked, config);
    outcome.wall_s = walked.wall_s;
    store.recordReevaluation(request.individual, outcome, environment, "simulation");
    result.outcomes.push_back(std::move(outcome));
  }
  return result;
}

}  // namespace dyret
