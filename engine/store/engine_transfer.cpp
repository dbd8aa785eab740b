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

/// Mean speed of a re-evaluation's walks.
double meanSpeed(const Reevaluation& walks, std::size_t speed) {
  const std::vector<double> speeds = walks.samples()[speed];
  return std::accumulate(speeds.begin(), speeds.end(), 0.0) / double(speeds.size());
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
  for (std::int64_t id : ids) {
    ReevaluationRequest request;
    request.individual = id;
    request.times = times;
    TransferRow row;
    row.individual = id;
    request.physics = check.run_engine;
    row.speed_run_engine = meanSpeed(reevaluate(store, request), speed);
    request.physics = check.other_engine;
    row.speed_other_engine = meanSpeed(reevaluate(store, request), speed);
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
