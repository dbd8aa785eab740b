#include "engine/eval/step_convergence.h"

#include <algorithm>
#include <cmath>

#include "engine/core/format.h"
#include "engine/eval/batch_evaluator.h"

namespace dyret {

namespace {

struct Means {
  double speed{0.0};
  double stability{0.0};
  int falls{0};
};

Means meansOf(const std::vector<EvaluationResult>& results) {
  Means m;
  for (const EvaluationResult& r : results) {
    m.speed += r.speed_m_per_min;
    m.stability += r.stability;
    m.falls += r.status == EvaluationStatus::kFell ? 1 : 0;
  }
  const double n = std::max<double>(1.0, double(results.size()));
  m.speed /= n;
  m.stability /= n;
  return m;
}

}  // namespace

double relativeDifference(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale > 0.0 ? std::abs(a - b) / scale : 0.0;
}

StepConvergence measureStepConvergence(const RobotModel& model,
                                       const std::vector<ConvergenceCell>& cells,
                                       const EvaluationProtocol& protocol,
                                       const EvaluationEnvironment& environment, int seeds,
                                       int fine_factor, int threads,
                                       const std::function<void(const std::string&)>& progress) {
  StepConvergence table;
  table.step_s = environment.sim.time_step_s;
  table.fine_step_s = environment.sim.time_step_s / fine_factor;
  table.seeds = seeds;
  for (const ConvergenceCell& cell : cells) {
    std::vector<BatchItem> batch;
    for (int s = 0; s < seeds; ++s) {
      batch.push_back({cell.candidate, static_cast<std::uint64_t>(s + 1)});
    }
    EvaluationEnvironment coarse = environment;
    coarse.voltage_v = cell.voltage_v;
    EvaluationEnvironment fine = coarse;
    fine.sim.time_step_s = table.fine_step_s;
    const Means a = meansOf(evaluateBatch(model, batch, protocol, coarse, threads));
    const Means b = meansOf(evaluateBatch(model, batch, protocol, fine, threads));
    ConvergenceRow row;
    row.name = cell.name;
    row.voltage_v = cell.voltage_v;
    row.speed_m_per_min = a.speed;
    row.fine_speed_m_per_min = b.speed;
    row.stability = a.stability;
    row.fine_stability = b.stability;
    row.falls = a.falls;
    row.fine_falls = b.falls;
    row.speed_rel_err = relativeDifference(a.speed, b.speed);
    row.stability_rel_err = relativeDifference(a.stability, b.stability);
    table.worst_speed_rel_err = std::max(table.worst_speed_rel_err, row.speed_rel_err);
    table.rows.push_back(row);
    if (progress) {
      progress(cell.name + " at " + formatFixed(cell.voltage_v, 1) + " V: " +
               formatFixed(a.speed, 2) + " vs " + formatFixed(b.speed, 2) + " m/min (" +
               formatFixed(100 * row.speed_rel_err, 1) + " %)");
    }
  }
  return table;
}

}  // namespace dyret
