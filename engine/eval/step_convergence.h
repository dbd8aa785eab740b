#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/eval/batch_evaluator.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/protocol.h"
#include "engine/gait/candidate.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// |a - b| relative to the larger of the two: 0 when equal (both fell: 0 and 0), 100 % when one
/// walked and the other fell, so a cell's error stays readable.
double relativeDifference(double a, double b);

/// How far the mean of `a` is from the mean of `b`, the same noise seeds walked two ways:
/// relativeDifference of the means, with the 95 % upper bound of that distance (from the paired
/// differences' Student-t interval) and whether the interval leaves out 0, i.e. the two differ by
/// more than the seeds' scatter explains. A few seeds of a chaotic walk do not pin a mean down
/// to 1 %; the bound says how far they do.
struct SeededDifference {
  double rel_err{0.0};
  double rel_err_upper95{0.0};  ///< equal to rel_err when there is no interval (one seed)
  bool apart{false};
  bool has_interval{false};
};
SeededDifference seededDifference(const std::vector<double>& a, const std::vector<double>& b);

/// A cell's candidate once for each of the noise seeds 1..seeds: both tables walk these.
std::vector<BatchItem> seededBatch(const Candidate& candidate, int seeds);

/// A cell's walks, one per noise seed in the batch's order: what seededDifference compares.
struct SeedWalks {
  std::vector<double> speeds;
  std::vector<double> stabilities;
  int falls{0};
};
SeedWalks seedWalks(const std::vector<EvaluationResult>& results);

/// One cell of the convergence table: a gait on a morphology at a supply voltage.
struct ConvergenceCell {
  std::string name;  ///< "short, base"
  Candidate candidate;
  double voltage_v{kNominalSupplyV};
};

/// A cell walked at the default physics step and at a finer one, over several noise seeds.
struct ConvergenceRow {
  std::string name;
  double voltage_v{0.0};
  double speed_m_per_min{0.0};       ///< mean over the seeds, default step
  double fine_speed_m_per_min{0.0};  ///< mean over the seeds, finer step
  double stability{0.0};
  double fine_stability{0.0};
  int falls{0};  ///< seeds that fell, default step
  int fine_falls{0};
  /// |default - fine| / max(|default|, |fine|) of the mean speeds, with its 95 % bound
  SeededDifference speed_difference;
  SeededDifference stability_difference;
};

struct StepConvergence {
  double step_s{0.0};
  double fine_step_s{0.0};
  int seeds{0};
  std::vector<ConvergenceRow> rows;
  double worst_speed_rel_err{0.0};  ///< over the rows
  double worst_speed_rel_err_upper95{0.0};
};

/// Measures how far each cell's result at `environment`'s physics step is from the result at a
/// step `fine_factor` times finer (speed and stability means over `seeds` noise seeds, falls
/// counted). The evaluations of a cell run on `threads` threads; the figures do not depend on it.
StepConvergence measureStepConvergence(const RobotModel& model,
                                       const std::vector<ConvergenceCell>& cells,
                                       const EvaluationProtocol& protocol,
                                       const EvaluationEnvironment& environment, int seeds,
                                       int fine_factor, int threads,
                                       const std::function<void(const std::string&)>& progress = {});

}  // namespace dyret
