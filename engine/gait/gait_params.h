#pragma once

#include <Eigen/Core>
#include <string_view>
#include <variant>

namespace dyret {

/// The high-level controller (thesis papers P1-P3): a few human-readable parameters. Defaults are
/// the P2 "base gait".
struct HighLevelGait {
  double step_length_mm{185.0};
  double step_height_mm{75.0};
  double step_smoothing_mm{50.0};
  double frequency_hz{0.275};
  double lift_duration{0.2};  ///< fraction of the period a foot is in the air
  double wag_phase{0.0};      ///< periods
  double wag_amplitude_x_mm{15.0};
  double wag_amplitude_y_mm{10.0};
  bool operator==(const HighLevelGait&) const = default;
};

/// The variable-complexity controller (P4): the spline's control points are parameters. Defaults
/// are the centres of the complexity map (the "conservative" gait), at the lowest frequency.
struct VariableComplexityGait {
  double ground_front_y_mm{50.0};
  double ground_back_y_mm{-100.0};
  Eigen::Vector3d air1_mm{0.0, 75.0, 30.0};
  Eigen::Vector3d air2_mm{0.0, 0.0, 50.0};
  Eigen::Vector3d air3_mm{0.0, -75.0, 30.0};
  double lift_duration{0.175};
  double frequency_hz{0.25};
  double wag_phase{0.0};  ///< periods
  double wag_amplitude_x_mm{0.0};
  double wag_amplitude_y_mm{0.0};
  /// Scales the spline in x and y about the stance centre (z unchanged); 1 in evolution.
  double spline_scaling{1.0};
  bool operator==(const VariableComplexityGait&) const = default;
};

/// A gait of either controller.
using GaitParams = std::variant<HighLevelGait, VariableComplexityGait>;

/// Wag (body sway) parameters shared by both controllers.
struct WagParams {
  double phase{0.0};
  double amplitude_x_mm{0.0};
  double amplitude_y_mm{0.0};
};

/// "high_level" or "variable_complexity", the names used in files.
std::string_view controllerName(const GaitParams& gait);
double frequencyHz(const GaitParams& gait);
double liftDuration(const GaitParams& gait);
WagParams wagParams(const GaitParams& gait);
/// Length of the stance stroke (mm): step_length, or front minus back ground point (scaled).
double stepLengthMm(const GaitParams& gait);
/// Open-loop speed step_length x frequency (m/min).
double theoreticalSpeedMPerMin(const GaitParams& gait);

/// The cap the thesis put on the high-level controller's theoretical speed.
inline constexpr double kTheoreticalSpeedCapMPerMin = 10.0;

}  // namespace dyret
