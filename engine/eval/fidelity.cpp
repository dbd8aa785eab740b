#include "engine/eval/fidelity.h"

#include <algorithm>
#include <map>

#include "engine/core/format.h"
#include "engine/gait/stance_speed.h"
#include "engine/stats/nonparametric.h"

namespace dyret {

namespace {

CellFidelity walkCell(const RobotModel& model, const MeasuredWalks& walks,
                      const MeasuredCell& cell, const EvaluationEnvironment& environment,
                      int seeds, int threads) {
  CellFidelity f;
  f.condition = cell.condition;
  f.label = cell.label;
  f.measured_n = cell.n;
  f.measured_mean = cell.mean_m_per_min;
  f.measured_min = cell.min_m_per_min;
  f.measured_max = cell.max_m_per_min;
  f.stance_speed_m_per_min = stanceSpeedMPerMin(
      GaitPlanner(cell.candidate.gait, cell.candidate.morphology, cell.candidate.rules()));
  for (const EvaluationResult& r :
       walkMeasuredCell(model, walks, cell, environment, seeds, threads)) {
    f.speeds.push_back(r.speed_m_per_min);
    f.falls += r.status == EvaluationStatus::kFell ? 1 : 0;
  }
  const SampleSummary s = summarize(f.speeds);
  f.mean = s.mean;
  f.min = s.min;
  f.max = s.max;
  f.rel_err = (f.mean - f.measured_mean) / f.measured_mean;
  const double measured_range = f.measured_max - f.measured_min;
  f.spread_ratio = measured_range > 0.0 ? (f.max - f.min) / measured_range : 0.0;
  return f;
}

}  // namespace

FidelityReport measureFidelity(const RobotModel& model, const MeasuredWalks& walks,
                               const EvaluationEnvironment& environment, int seeds, int threads,
                               const std::function<void(const std::string&)>& progress) {
  FidelityReport report;
  report.source = walks.source;
  report.robot = walks.robot.name;
  report.seeds = seeds;
  for (const MeasuredCell& cell : walks.cells) {
    report.cells.push_back(walkCell(model, walks, cell, environment, seeds, threads));
    const CellFidelity& f = report.cells.back();
    report.worst_abs_rel_err = std::max(report.worst_abs_rel_err, std::abs(f.rel_err));
    if (progress) {
      progress(f.condition + ", " + f.label + ": " + formatFixed(f.mean, 3) + " m/min against " +
               formatFixed(f.measured_mean, 3) + " (" + formatFixed(100 * f.rel_err, 1) + " %)");
    }
  }

  // Every pair within a condition, in the measured order; Holm over the condition's pairs.
  std::map<std::string, std::vector<std::size_t>> by_condition;
  std::vector<std::string> conditions;
  for (std::size_t i = 0; i < report.cells.size(); ++i) {
    auto& list = by_condition[report.cells[i].condition];
    if (list.empty()) {
      conditions.push_back(report.cells[i].condition);
    }
    list.push_back(i);
  }
  for (const std::string& condition : conditions) {
    const auto& members = by_condition[condition];
    std::vector<PairFidelity> pairs;
    for (std::size_t x = 0; x < members.size(); ++x) {
      for (std::size_t y = x + 1; y < members.size(); ++y) {
        const CellFidelity* a = &report.cells[members[x]];
        const CellFidelity* b = &report.cells[members[y]];
        if (b->measured_mean > a->measured_mean) {
          std::swap(a, b);
        }
        PairFidelity p;
        p.condition = condition;
        p.faster = a->label;
        p.slower = b->label;
        p.measured_ranges_overlap = b->measured_max >= a->measured_min;
        p.simulated_same_order = a->mean > b->mean;
        p.p_value = mannWhitneyU(a->speeds, b->speeds).p_value;
        pairs.push_back(p);
      }
    }
    std::vector<double> p_values;
    for (const PairFidelity& p : pairs) {
      p_values.push_back(p.p_value);
    }
    const std::vector<double> adjusted = holmAdjust(p_values);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      pairs[k].p_holm = adjusted[k];
      pairs[k].significant = adjusted[k] < 0.05;
      report.pairs.push_back(pairs[k]);
    }
  }
  return report;
}

}  // namespace dyret
