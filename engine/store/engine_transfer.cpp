#include "engine/store/engine_transfer.h"

#include <algorithm>
#include <numeric>
#include <optional>

#include "engine/core/error.h"
#include "engine/eval/cross_engine.h"
#include "engine/eval/physics_factory.h"
#include "engine/store/reevaluation.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"

namespace dyret {

namespace {

constexpr double kSpeedFloorMPerMin = 0.1;

std::optional<std::size_t> speedObjective(const std::vector<ObjectiveSpec>& objectives) {
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    if (objectives[k].name == "speed")
      return k;
  }
  return std::nullopt;
}

PhysicsEngine otherEngine(PhysicsEngine engine) {
  return engine == PhysicsEngine::kBullet ? PhysicsEngine::kMujoco : PhysicsEngine::kBullet;
}

double mean(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

/// An individual's re-walks in one environment, in the order walked: the i-th had the i-th seed.
std::vector<double> heldSpeeds(const std::vector<StoredEvaluation>& held, std::int64_t individual,
                               const std::string& environment, std::size_t speed) {
  std::vector<double> speeds;
  for (const StoredEvaluation& e : held) {
    if (e.kind == EvaluationKind::kReevaluation && e.individual_id == individual &&
        e.environment == environment && e.objectives.size() > speed) {
      speeds.push_back(e.objectives[speed]);
    }
  }
  return speeds;
}

/// The mean speed of `times` walks of the request: the run's own re-walks of it where it holds
/// them (the same environment, so the same seeds), the missing ones walked now and kept.
double meanSpeed(RunStore& store, ReevaluationRequest request, std::size_t speed,
                 const std::vector<StoredEvaluation>& held) {
  std::vector<double> speeds =
      heldSpeeds(held, request.individual, reevaluationEnvironment(store, request), speed);
  const int wanted = request.times;
  if (int(speeds.size()) < wanted) {
    request.first = int(speeds.size());
    request.times = wanted - int(speeds.size());
    const std::vector<double> walked = reevaluate(store, request).samples()[speed];
    speeds.insert(speeds.end(), walked.begin(), walked.end());
  }
  speeds.resize(std::size_t(wanted));
  return mean(speeds);
}

}  // namespace

TransferCheck checkTransfer(RunStore& store, bool every_individual, int times, double tolerance,
                            const TransferProgress& progress) {
  requirePhysicsEngine(PhysicsEngine::kMujoco, "transfer");
  const ExperimentConfig config = runConfig(store);
  if (config.isTestProblem()) {
    throw ConfigError(store.path().string() + ": a " + config.problem +
                      " run walks in no physics engine");
  }
  const auto speed = speedObjective(config.resolvedObjectives());
  if (!speed) {
    throw ConfigError(store.path().string() + ": the run has no speed objective to compare");
  }
  TransferCheck check;
  check.run_engine = config.physics;
  check.other_engine = otherEngine(config.physics);
  check.tolerance = tolerance;
  check.times = times;

  std::vector<std::int64_t> ids;
  if (every_individual) {
    for (const StoredIndividual& individual : store.individuals())
      ids.push_back(individual.id);
  } else {
    for (const ReportIndividual& individual : buildRunReport(store).front) {
      ids.push_back(individual.id);
    }
  }
  const std::vector<StoredEvaluation> held = store.evaluations();
  for (std::int64_t id : ids) {
    ReevaluationRequest request;
    request.individual = id;
    request.times = times;
    TransferRow row;
    row.individual = id;
    request.physics = check.run_engine;
    row.speed_run_engine = meanSpeed(store, request, *speed, held);
    request.physics = check.other_engine;
    row.speed_other_engine = meanSpeed(store, request, *speed, held);
    row.disagreement =
        relativeDifference(row.speed_run_engine, row.speed_other_engine, kSpeedFloorMPerMin);
    row.flagged = row.disagreement > tolerance;
    check.flagged += row.flagged ? 1 : 0;
    check.rows.push_back(row);
    if (progress && !progress(row, check.rows.size(), ids.size())) {
      check.stopped = check.rows.size() < ids.size();
      break;
    }
  }
  return check;
}

std::map<std::int64_t, double> heldDisagreements(const RunStore& store) {
  std::map<std::int64_t, double> disagreements;
  const ExperimentConfig config = runConfig(store);
  if (config.isTestProblem())
    return disagreements;
  const std::vector<StoredEvaluation> held = store.evaluations();
  // What the evolution measured, where every evaluation walked in both engines.
  for (const StoredEvaluation& e : held) {
    const auto measured = e.measurements.find("engine_disagreement");
    if (e.told() && measured != e.measurements.end())
      disagreements[e.individual_id] = measured->second;
  }
  const auto speed = speedObjective(config.resolvedObjectives());
  if (!speed || held.empty())
    return disagreements;
  // A transfer check's walks (in the environment it walks in, which no individual changes).
  ReevaluationRequest request;
  request.individual = held.front().individual_id;
  request.physics = config.physics;
  const std::string own = reevaluationEnvironment(store, request);
  request.physics = otherEngine(config.physics);
  const std::string other = reevaluationEnvironment(store, request);
  // Each individual's walks in each engine, in the order walked (the i-th with the i-th seed).
  std::map<std::int64_t, std::pair<std::vector<double>, std::vector<double>>> walks;
  for (const StoredEvaluation& e : held) {
    if (e.kind != EvaluationKind::kReevaluation || e.objectives.size() <= *speed)
      continue;
    if (e.environment == own)
      walks[e.individual_id].first.push_back(e.objectives[*speed]);
    else if (e.environment == other)
      walks[e.individual_id].second.push_back(e.objectives[*speed]);
  }
  for (auto& [id, speeds] : walks) {
    auto& [in_own, in_other] = speeds;
    const std::size_t n = std::min(in_own.size(), in_other.size());
    if (n == 0)
      continue;
    in_own.resize(n);
    in_other.resize(n);
    disagreements[id] = relativeDifference(mean(in_own), mean(in_other), kSpeedFloorMPerMin);
  }
  return disagreements;
}

}  // namespace dyret
