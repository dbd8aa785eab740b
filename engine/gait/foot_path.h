#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/gait/gait_params.h"
#include "engine/gait/looping_spline.h"

namespace dyret {

/// One foot's closed path in the gait frame (mm; z = 0 is the ground, before the ground clamp)
/// and its time map: the stance covers the first step_length of arc length in the ground
/// fraction of the period, the swing the rest of the loop in the lift duration.
class FootPath {
 public:
  /// @param control_points the two ground points first (front, back), then the air points.
  FootPath(std::vector<Eigen::Vector3d> control_points, double step_length_mm,
           double lift_duration);

  /// Position (mm, gait frame, unclamped) at a leg phase in [0, 1).
  Eigen::Vector3d atLegPhase(double leg_phase) const;
  /// Arc length from the front ground point at a leg phase.
  double arcLengthAtLegPhase(double leg_phase) const;
  bool inSwing(double leg_phase) const { return leg_phase >= 1.0 - lift_duration_; }

  const LoopingSpline& spline() const { return spline_; }
  double stepLengthMm() const { return step_length_mm_; }
  double liftDuration() const { return lift_duration_; }

 private:
  LoopingSpline spline_;
  double step_length_mm_;
  double lift_duration_;
};

/// The high-level controller's five control points from step length L, height H and smoothing S:
/// (0, L/2, 0), (0, -L/2, 0), (0, -L/2, H/1.5), (0, 0, H), (0, L/2 + S, H/4).
std::vector<Eigen::Vector3d> highLevelControlPoints(const HighLevelGait& gait);

/// The variable-complexity controller's control points: the ground points sorted (larger y
/// first), scaled about the stance centre, then the three air points in the order (of the six)
/// that gives the shortest spline; the first such order wins ties.
std::vector<Eigen::Vector3d> variableComplexityControlPoints(const VariableComplexityGait& gait);

/// The foot path of either controller; `fixed_lift_duration` replaces the gait's where the
/// controller ignored it (ControllerRules).
FootPath makeFootPath(const GaitParams& gait,
                      std::optional<double> fixed_lift_duration = std::nullopt);

}  // namespace dyret
