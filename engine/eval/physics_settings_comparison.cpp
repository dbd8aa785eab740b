#include "engine/eval/physics_settings_comparison.h"

#include <algorithm>
#include <cmath>

#include "engine/core/format.h"
#include "engine/eval/batch_evaluator.h"
#include "engine/eval/simulation_benchmark.h"
#include "engine/stats/nonparametric.h"

namespace dyret {

void PhysicsSetting::applyTo(SimConfig& sim) const {
  sim.time_step_s = time_step_s;
  sim.solver_iterations = solver_iterations;
  sim.solver_residual_threshold = solver_residual_threshold;
  sim.solver_warm_start = solver_warm_start;
  sim.servo_drive = servo_drive;
}

std::vector<PhysicsSetting> candidatePhysicsSettings() {
  const SimConfig today;
  constexpr ServoDrive kMotor = ServoDrive::kSolverMotor;
  constexpr ServoDrive kTorque = ServoDrive::kJointTorque;
  return {
      {"default", today.time_step_s, today.solver_iterations, today.solver_residual_threshold,
       today.solver_warm_start, today.servo_drive},
      {"5 iterations", 1.0 / 250.0, 5, 0.0, false, kMotor},
      {"early stop 1e-5", 1.0 / 250.0, 10, 1e-5, false, kMotor},
      {"early stop 1e-5, warm start", 1.0 / 250.0, 10, 1e-5, true, kMotor},
      {"1/200 s", 1.0 / 200.0, 10, 0.0, false, kMotor},
      {"1/500 s, 5 iterations", 1.0 / 500.0, 5, 0.0, false, kMotor},
      {"1/500 s", 1.0 / 500.0, 10, 0.0, false, kMotor},
      {"servo torques", 1.0 / 250.0, 10, 0.0, false, kTorque},
      {"servo torques, 5 iterations", 1.0 / 250.0, 5, 0.0, false, kTorque},
      {"servo torques, early stop 1e-5", 1.0 / 250.0, 10, 1e-5, false, kTorque},
      {"servo torques, 1/300 s", 1.0 / 300.0, 10, 0.0, false, kTorque},
      // The cheapest step this table has: what a 2.5x gain would cost in fidelity.
      {"servo torques, 5 iterations, 1/200 s", 1.0 / 200.0, 5, 0.0, false, kTorque},
      // The cheapest step at the step the walks converge at: what 1 % would cost in speed.
      {"servo torques, 5 iterations, 1/500 s", 1.0 / 500.0, 5, 0.0, false, kTorque},
  };
}

PhysicsSetting referencePhysicsSetting() {
  return {"reference", 1.0 / 1000.0, 50, 0.0, false, ServoDrive::kSolverMotor};
}

namespace {

/// One pass over every cell at a setting: the cells' walks and the pass's speed.
struct Pass {
  std::vector<SeedWalks> cells;
  double wall_s{0.0};
  std::int64_t steps{0};
  std::int64_t iterations{0};
  double simulated_s{0.0};
};

Pass walkCells(const RobotModel& model, const std::vector<ConvergenceCell>& cells,
               const EvaluationProtocol& protocol, const EvaluationEnvironment& environment,
               const PhysicsSetting& setting, int seeds) {
  Pass pass;
  for (const ConvergenceCell& cell : cells) {
    EvaluationEnvironment env = environment;
    env.voltage_v = cell.voltage_v;
    setting.applyTo(env.sim);
    const std::vector<EvaluationResult> results =
        evaluateBatch(model, seededBatch(cell.candidate, seeds), protocol, env, 1);
    for (const EvaluationResult& r : results) {
      pass.wall_s += r.wall_s;
      pass.steps += r.sim_steps;
      pass.iterations += r.solver_iterations;
      pass.simulated_s += double(r.sim_steps) * setting.time_step_s;
    }
    pass.cells.push_back(seedWalks(results));
  }
  return pass;
}

}  // namespace

PhysicsSettingsComparison comparePhysicsSettings(
    const RobotModel& model, const std::vector<ConvergenceCell>& cells,
    const EvaluationProtocol& protocol, const EvaluationEnvironment& environment,
    const std::vector<PhysicsSetting>& settings, const PhysicsSetting& reference, int seeds,
    int repeats, const std::function<void(const std::string&)>& progress) {
  PhysicsSettingsComparison table;
  table.seeds = seeds;
  table.repeats = repeats;
  table.reference = reference;
  for (const ConvergenceCell& cell : cells) {
    table.cell_names.push_back(cell.name + " " + formatFixed(cell.voltage_v, 0) + " V");
  }
  const Pass fine = walkCells(model, cells, protocol, environment, reference, seeds);
  for (const SeedWalks& walks : fine.cells) {
    const SampleSummary speed = summarize(walks.speeds);
    table.reference_speed.push_back(speed.mean);
    table.reference_stability.push_back(summarize(walks.stabilities).mean);
    table.reference_speed_scatter.push_back(speed.mean != 0.0 ? speed.sd / std::abs(speed.mean)
                                                              : 0.0);
    table.reference_falls += walks.falls;
  }
  if (progress) {
    progress("reference walked (" + formatFixed(fine.wall_s, 1) + " s)");
  }
  for (const PhysicsSetting& setting : settings) {
    PhysicsSettingRow row;
    row.setting = setting;
    table.rows.push_back(row);
  }
  std::vector<std::vector<double>> speedups(settings.size());
  // Rounds over all settings, so that each round's ratios to the default share the machine's
  // state of that moment.
  for (int r = 0; r < repeats; ++r) {
    double default_rtf = 0.0;
    for (std::size_t i = 0; i < settings.size(); ++i) {
      const Pass pass = walkCells(model, cells, protocol, environment, settings[i], seeds);
      PhysicsSettingRow& row = table.rows[i];
      const double rtf = pass.simulated_s / std::max(pass.wall_s, 1e-9);
      row.steps_per_s.push_back(double(pass.steps) / std::max(pass.wall_s, 1e-9));
      row.real_time_factors.push_back(rtf);
      if (i == 0) {
        default_rtf = rtf;
      }
      speedups[i].push_back(rtf / std::max(default_rtf, 1e-9));
      if (r == 0) {
        row.iterations_per_step =
            double(pass.iterations) / double(std::max<std::int64_t>(1, pass.steps));
        for (std::size_t c = 0; c < cells.size(); ++c) {
          const SeededDifference speed =
              seededDifference(pass.cells[c].speeds, fine.cells[c].speeds);
          const SeededDifference stability =
              seededDifference(pass.cells[c].stabilities, fine.cells[c].stabilities);
          row.cell_speed.push_back(speed);
          row.cell_stability.push_back(stability);
          row.worst_speed_rel_err = std::max(row.worst_speed_rel_err, speed.rel_err);
          row.worst_stability_rel_err = std::max(row.worst_stability_rel_err, stability.rel_err);
          row.worst_speed_rel_err_upper95 =
              std::max(row.worst_speed_rel_err_upper95, speed.rel_err_upper95);
          row.worst_stability_rel_err_upper95 =
              std::max(row.worst_stability_rel_err_upper95, stability.rel_err_upper95);
          row.cells_apart += speed.apart || stability.apart ? 1 : 0;
          row.falls += pass.cells[c].falls;
        }
      }
      if (progress) {
        progress("round " + std::to_string(r + 1) + "/" + std::to_string(repeats) + ", " +
                 settings[i].name + ": real-time factor " + formatFixed(rtf, 1));
      }
    }
  }
  for (std::size_t i = 0; i < settings.size(); ++i) {
    table.rows[i].speedup_median = median(speedups[i]);
  }
  return table;
}

}  // namespace dyret
