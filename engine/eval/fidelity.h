#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/eval/measured_walks.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// One measured cell against its simulated re-evaluations.
struct CellFidelity {
  std::string condition;
  std::string label;
  int measured_n{0};
  double measured_mean{0.0}, measured_min{0.0}, measured_max{0.0};
  std::vector<double> speeds;  ///< one per noise seed (m/min; 0 for a fall)
  int falls{0};
  double mean{0.0}, min{0.0}, max{0.0};
  double rel_err{0.0};       ///< (simulated - measured) / measured mean
  double spread_ratio{0.0};  ///< simulated range / measured range (0 when the measured is 0)
  /// The cell's gait's stance speed on its morphology (the body's if no foot slipped): the
  /// measured and the simulated mean are each read against it.
  double stance_speed_m_per_min{0.0};
};

/// Two cells of one condition, in the measured order (the faster first).
struct PairFidelity {
  std::string condition;
  std::string faster, slower;  ///< labels, as measured
  bool measured_ranges_overlap{false};
  bool simulated_same_order{false};  ///< simulated mean of `faster` above that of `slower`
  double p_value{1.0};               ///< Mann-Whitney U on the simulated speeds, two-sided
  double p_holm{1.0};                ///< Holm-adjusted within the condition
  bool significant{false};           ///< p_holm < 0.05
};

struct FidelityReport {
  std::string source;
  std::string robot;
  int seeds{0};
  std::vector<CellFidelity> cells;
  std::vector<PairFidelity> pairs;
  double worst_abs_rel_err{0.0};
};

/// Walks every measured cell `seeds` times (noise seeds 1..seeds, the evaluation noise of
/// `environment`, the cell's surface and voltage, the robot's servos and rate) and compares:
/// per cell the mean, range and relative error; per condition every pair's order, with
/// Mann-Whitney U + Holm on the simulated speeds. The figures do not depend on `threads`.
FidelityReport measureFidelity(const RobotModel& model, const MeasuredWalks& walks,
                               const EvaluationEnvironment& environment, int seeds, int threads,
                               const std::function<void(const std::string&)>& progress = {});

}  // namespace dyret
