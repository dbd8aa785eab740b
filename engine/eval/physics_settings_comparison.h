#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/eval/evaluation.h"
#include "engine/eval/protocol.h"
#include "engine/eval/step_convergence.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// One way of stepping the physics: the knobs that trade the solver's work for accuracy.
struct PhysicsSetting {
  std::string name;
  double time_step_s{1.0 / 250.0};
  int solver_iterations{10};
  double solver_residual_threshold{0.0};
  bool solver_warm_start{false};
  ServoDrive servo_drive{ServoDrive::kSolverMotor};

  void applyTo(SimConfig& sim) const;
};

/// The settings `bench --physics-settings` measures: today's default first, then candidates.
std::vector<PhysicsSetting> candidatePhysicsSettings();
/// The reference the settings are judged against: 1/1000 s, 50 iterations, the servos as solver
/// motors (at that step both drives are the same motor: the reference is the physics, not a
/// drive's).
PhysicsSetting referencePhysicsSetting();

/// A setting's speed and its distance from the reference on every cell.
struct PhysicsSettingRow {
  PhysicsSetting setting;
  std::vector<double> steps_per_s;        ///< one figure per repeat (all cells' walks)
  std::vector<double> real_time_factors;  ///< simulated seconds per wall second, per repeat
  /// Median real-time factor relative to the default's, each repeat timed beside the default's
  /// (interleaved), so a noisy machine shifts both.
  double speedup_median{1.0};
  double iterations_per_step{0.0};
  double worst_speed_rel_err{0.0};  ///< over the cells, mean speed against the reference's
  double worst_stability_rel_err{0.0};
  /// The worst cell's 95 % upper bound on those errors (seededDifference): what the seeds walked
  /// show the setting to be within. Equal to the errors with one seed.
  double worst_speed_rel_err_upper95{0.0};
  double worst_stability_rel_err_upper95{0.0};
  /// Cells where the setting's speed or stability differs from the reference's by more than the
  /// seeds' scatter explains (the paired 95 % interval leaves out 0).
  int cells_apart{0};
  int falls{0};  ///< walks that fell, over all cells and seeds
  std::vector<SeededDifference> cell_speed;  ///< per cell: the error and its 95 % bound
  std::vector<SeededDifference> cell_stability;
};

struct PhysicsSettingsComparison {
  int seeds{0};
  int repeats{0};
  PhysicsSetting reference;
  std::vector<double> reference_speed;  ///< per cell, mean over the seeds
  std::vector<double> reference_stability;
  /// Per cell, the reference's seed-to-seed standard deviation of the speed, relative to its
  /// mean: how chaotic the cell is, and so how many seeds a 1 % figure would need.
  std::vector<double> reference_speed_scatter;
  int reference_falls{0};
  std::vector<std::string> cell_names;  ///< "short, base 15 V"
  std::vector<PhysicsSettingRow> rows;  ///< rows[0] is the default
};

/// Walks every cell with `seeds` noise seeds at each setting (one thread, so the time is one
/// core's) and at the reference. Speed and stability errors are those of the means over the
/// seeds, |a - b| / max(|a|, |b|) as the convergence table's, with their 95 % bounds from the
/// seeds' paired differences. Each setting is timed `repeats`
/// times, interleaved with the default, and the results of the first repeat are kept (they are
/// deterministic).
PhysicsSettingsComparison comparePhysicsSettings(
    const RobotModel& model, const std::vector<ConvergenceCell>& cells,
    const EvaluationProtocol& protocol, const EvaluationEnvironment& environment,
    const std::vector<PhysicsSetting>& settings, const PhysicsSetting& reference, int seeds,
    int repeats, const std::function<void(const std::string&)>& progress = {});

}  // namespace dyret
