#include "engine/store/engine_transfer.h"

#include <numeric>

#include "engine/core/error.h"
#include "engine/eval/cross_engine.h"
#include "engine/eval/physics_factory.h"
#include "engine/store/reevaluation.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"

namespace dyret {

namespace {

constexpr double kSpeedFloorMPerMin = 0.1;

/// The mean speed of `times` walks of the request: the run's own re-walks of it where it holds
/// them (the same environment, so the same seeds), the missing ones walked now and kept.
double meanSpeed(RunStore& store, ReevaluationRequest request, std::size_t speed,
                 const std::vector<StoredEvaluation>& held) {
  const std::string environment = reevaluationEnvironment(store, request);
  std::vector<double> speeds;
  for (const StoredEvaluation& e : held) {
    if (e.kind == EvaluationKind::kReevaluation && e.individual_id == request.individual &&
        e.environment == environment && e.objectives.size() > speed) {
      speeds.push_back(e.objectives[speed]);
    }
  }
  const int wanted = request.times;
  if (int(speeds.size()) < wanted) {
    request.first = int(speeds.size());
    request.times = wanted - int(speeds.size());
    const std::vector<double> walked = reevaluate(store, request).samples()[speed];
    speeds.insert(speeds.end(), walked.begin(), walked.end());
  }
  speeds.resize(std::size_t(wanted));
  return std::accumulate(speeds.begin(), speeds.end(), 0.0) / double(wanted);
}

}  // namespace

TransferCheck checkTransfer(RunStore& store, bool every_individual, int times, double tolerance,
                            const std::function<void(const TransferRow&)>& progress) {
  requirePhysicsEngine(PhysicsEngine::kMujoco, "transfer");
  const ExperimentConfig config = runConfig(store);
  if (config.isTestProblem()) {
    throw ConfigError(store.path().string() + ": a " + config.problem +
                      " run walks in no physics engine");
  }
  const std::vector<ObjectiveSpec> objectives = config.resolvedObjectives();
  std::size_t speed = objectives.size();
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    if (objectives[k].name == "speed")
      speed = k;
  }
  if (speed == objectives.size()) {
    throw ConfigError(store.path().string() + ": the run has no speed objective to compare");
  }
  TransferCheck check;
  check.run_engine = config.physics;
  check.other_engine =
      config.physics == PhysicsEngine::kBullet ? PhysicsEngine::kMujoco : PhysicsEngine::kBullet;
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
    row.speed_run_engine = meanSpeed(store, request, speed, held);
    request.physics = check.other_engine;
    row.speed_other_engine = meanSpeed(store, request, speed, held);
    row.disagreement =
        relativeDifference(row.speed_run_engine, row.speed_other_engine, kSpeedFloorMPerMin);
    row.flagged = row.disagreement > tolerance;
    check.flagged += row.flagged ? 1 : 0;
    check.rows.push_back(row);
    if (progress)
      progress(row);
  }
  return check;
}

}  // namespace dyret
