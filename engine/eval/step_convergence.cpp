#include "engine/eval/step_convergence.h"

#include <algorithm>
#include <cmath>

#include "engine/core/format.h"
#include "engine/eval/batch_evaluator.h"
#include "engine/stats/nonparametric.h"
#include "engine/stats/paired_difference.h"

namespace dyret {

double relativeDifference(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale > 0.0 ? std::abs(a - b) / scale : 0.0;
}

std::vector<BatchItem> seededBatch(const Candidate& candidate, int seeds) {
  std::vector<BatchItem> batch;
  for (int s = 0; s < seeds; ++s) {
    batch.push_back({candidate, static_cast<std::uint64_t>(s + 1)});
  }
  return batch;
}

SeedWalks seedWalks(const std::vector<EvaluationResult>& results) {
  SeedWalks walks;
  for (const EvaluationResult& r : results) {
    walks.speeds.push_back(r.speed_m_per_min);
    walks.stabilities.push_back(r.stability);
    walks.falls += r.status == EvaluationStatus::kFell ? 1 : 0;
  }
  return walks;
}

SeededDifference seededDifference(const std::vector<double>& a, const std::vector<double>& b) {
  const PairedDifference d = pairedDifference(a, b);
  const double mean_a = summarize(a).mean;
  const double mean_b = summarize(b).mean;
  const double scale = std::max(std::abs(mean_a), std::abs(mean_b));
  SeededDifference out;
  out.rel_err = relativeDifference(mean_a, mean_b);
  out.rel_err_upper95 = out.rel_err;
  out.has_interval = d.has_interval;
  if (d.has_interval && scale > 0.0) {
    out.rel_err_upper95 = (std::abs(d.mean) + d.half_width_95) / scale;
    out.apart = std::abs(d.mean) > d.half_width_95;
  }
  return out;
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
    const std::vector<BatchItem> batch = seededBatch(cell.candidate, seeds);
    EvaluationEnvironment coarse = environment;
    coarse.voltage_v = cell.voltage_v;
    EvaluationEnvironment fine = coarse;
    fine.sim.time_step_s = table.fine_step_s;
    const SeedWalks a = seedWalks(evaluateBatch(model, batch, protocol, coarse, threads));
    const SeedWalks b = seedWalks(evaluateBatch(model, batch, protocol, fine, threads));
    ConvergenceRow row;
    row.name = cell.name;
    row.voltage_v = cell.voltage_v;
    row.speed_m_per_min = summarize(a.speeds).mean;
    row.fine_speed_m_per_min = summarize(b.speeds).mean;
    row.stability = summarize(a.stabilities).mean;
    row.fine_stability = summarize(b.stabilities).mean;
    row.falls = a.falls;
    row.fine_falls = b.falls;
    row.speed_difference = seededDifference(a.speeds, b.speeds);
    row.stability_difference = seededDifference(a.stabilities, b.stabilities);
    table.worst_speed_rel_err = std::max(table.worst_speed_rel_err, row.speed_difference.rel_err);
    table.worst_speed_rel_err_upper95 =
        std::max(table.worst_speed_rel_err_upper95, row.speed_difference.rel_err_upper95);
    table.rows.push_back(row);
    if (progress) {
      progress(cell.name + " at " + formatFixed(cell.voltage_v, 1) +
               " V: " + formatFixed(row.speed_m_per_min, 2) + " vs " +
               formatFixed(row.fine_speed_m_per_min, 2) + " m/min (" +
               formatFixed(100 * row.speed_difference.rel_err, 1) + " %)");
    }
  }
  return table;
}

}  // namespace dyret
