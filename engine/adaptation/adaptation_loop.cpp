#include "engine/adaptation/adaptation_loop.h"

#include <algorithm>
#include <cmath>

#include "engine/eval/objectives.h"
#include "engine/gait/conservative_individual.h"

namespace dyret {

namespace {

Morphology morphologyOf(double femur_mm, double tibia_mm, const AdaptationSettings& settings) {
  return Morphology::uniform(femur_mm, tibia_mm, settings.limits);
}

/// Walks in steps while the legs move from `from` to `to` at the actuators' speed; the gait is
/// the new cell's, the lengths at each step those the legs reach by its end.
void walkWhileLegsMove(CourseWalker& walker, GridCell from, GridCell to,
                       const AdaptationSettings& settings, AdaptationIteration& record) {
  const double df = to.femurExtensionMm() - from.femurExtensionMm();
  const double dt = to.tibiaExtensionMm() - from.tibiaExtensionMm();
  const double move_s = std::max(std::abs(df), std::abs(dt)) / settings.actuator_speed_mm_per_s;
  const int steps = std::max(1, static_cast<int>(std::ceil(move_s / settings.step_walk_s - 1e-9)));
  EvaluationProtocol step = settings.measured_walk;
  step.name = "leg-move-step";
  step.distance_m = 1e6;  // a step ends on time only
  step.timeout_s = settings.step_walk_s;
  step.walk_back = false;
  const GaitParams gait = conservativeIndividualFor(to.femurExtensionMm(), to.tibiaExtensionMm(),
                                                    settings.frequency_hz);
  for (int k = 1; k <= steps; ++k) {
    const double reached = std::min(1.0, k * settings.step_walk_s / move_s);
    const CourseWalk walk =
        walker.walk(gait,
                    morphologyOf(from.femurExtensionMm() + reached * df,
                                 from.tibiaExtensionMm() + reached * dt, settings),
                    step);
    ++record.transition_walks;
    record.transition_distance_m += walk.distance_m;
    record.transition_energy_j += walk.energy_j;
    record.transition_s += walk.duration_s;
  }
}

}  // namespace

AdaptationSettings adaptationSettingsFor(const BaselinePlan& plan, int max_iterations) {
  AdaptationSettings settings;
  settings.measured_walk = plan.protocol;
  settings.frequency_hz = plan.frequency_hz;
  settings.max_iterations = max_iterations;
  settings.limits = plan.robot.limits;
  return settings;
}

std::string_view policyName(AdaptationPolicy policy) {
  switch (policy) {
    case AdaptationPolicy::kAdaptive:
      return "adaptive";
    case AdaptationPolicy::kStatic:
      return "static";
    case AdaptationPolicy::kOracle:
      return "oracle";
  }
  return "?";
}

AdaptationRun runAdaptation(CourseWalker& walker, AdaptationPolicy policy, GridCell start,
                            CotMapModel map, const OracleCells& oracle,
                            const AdaptationSettings& settings, double mass_kg,
                            const std::function<void(const AdaptationIteration&)>& progress,
                            const std::atomic<bool>* stop) {
  AdaptationRun run;
  run.policy = policy;
  GridCell cell = start;
  const auto oracleCell = [&](GridCell fallback) {
    const auto it = oracle.find(walker.surfaceHere());
    return it == oracle.end() ? fallback : it->second;
  };
  if (policy == AdaptationPolicy::kOracle) {
    cell = oracleCell(cell);
  }
  int stalled = 0;
  for (int i = 0; i < settings.max_iterations; ++i) {
    if (stop != nullptr && stop->load()) {
      break;
    }
    if (settings.course_length_m > 0.0 && walker.positionM() >= settings.course_length_m) {
      run.completed = true;
      break;
    }
    AdaptationIteration record;
    record.iteration = i;
    record.cell = cell;
    record.start_m = walker.positionM();
    record.surface = walker.surfaceHere();
    record.measured =
        walker.walk(conservativeIndividualFor(cell.femurExtensionMm(), cell.tibiaExtensionMm(),
                                              settings.frequency_hz),
                    morphologyOf(cell.femurExtensionMm(), cell.tibiaExtensionMm(), settings),
                    settings.measured_walk);
    const CourseWalk& walk = record.measured;
    run.falls += walk.fell ? 1 : 0;
    record.next = cell;
    if (policy == AdaptationPolicy::kAdaptive && walk.cost_of_transport) {
      // The robot's order: query with the latest features, choose, then add the walk.
      const double roughness = walk.roughness_mse_mm2.value_or(0.0);
      const double hardness = walk.hardness.value_or(0.0);
      const std::array<CotPrediction, 25> predictions = map.predict(roughness, hardness);
      record.next = nextCell(cell, predictions, *walk.cost_of_transport);
      if (record.next != cell) {
        record.predicted_next_cot = predictions[static_cast<std::size_t>(record.next.index())].cot;
      }
      map.add(cell, {roughness, hardness, *walk.cost_of_transport});
    } else if (policy == AdaptationPolicy::kOracle) {
      record.next = oracleCell(cell);
    }
    if (policy == AdaptationPolicy::kAdaptive && record.next != cell) {
      walkWhileLegsMove(walker, cell, record.next, settings, record);
    }
    run.measured_distance_m += walk.distance_m;
    run.measured_energy_j += walk.energy_j;
    run.distance_m += walk.distance_m + record.transition_distance_m;
    run.energy_j += walk.energy_j + record.transition_energy_j;
    run.duration_s += walk.duration_s + record.transition_s;
    cell = record.next;
    if (progress) {
      progress(record);
    }
    const bool moved = walk.distance_m + record.transition_distance_m > 0.01;
    run.iterations.push_back(std::move(record));
    stalled = moved ? 0 : stalled + 1;
    if (stalled >= 3) {
      break;  // the robot makes no headway: the course cannot be finished
    }
  }
  if (settings.course_length_m > 0.0 && walker.positionM() >= settings.course_length_m) {
    run.completed = true;
  }
  run.cost_of_transport = costOfTransport(run.measured_energy_j, mass_kg, run.measured_distance_m);
  run.overall_cost_of_transport = costOfTransport(run.energy_j, mass_kg, run.distance_m);
  return run;
}

}  // namespace dyret
