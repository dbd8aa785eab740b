#include "engine/gait/foot_path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace dyret {

FootPath::FootPath(std::vector<Eigen::Vector3d> control_points, double step_length_mm,
                   double lift_duration)
    : spline_(std::move(control_points)),
      step_length_mm_(step_length_mm),
      lift_duration_(lift_duration) {}

double FootPath::arcLengthAtLegPhase(double leg_phase) const {
  const double ground_fraction = 1.0 - lift_duration_;
  // As the robot's controller: the stance stroke is taken to be exactly step_length long.
  const double stance = std::min(step_length_mm_, spline_.totalLength());
  if (leg_phase < ground_fraction) {
    return (leg_phase / ground_fraction) * stance;
  }
  return stance + (spline_.totalLength() - stance) * (leg_phase - ground_fraction) / lift_duration_;
}

Eigen::Vector3d FootPath::atLegPhase(double leg_phase) const {
  return spline_.positionAtArcLength(arcLengthAtLegPhase(leg_phase));
}

std::vector<Eigen::Vector3d> highLevelControlPoints(const HighLevelGait& gait) {
  const double l = gait.step_length_mm;
  const double h = gait.step_height_mm;
  const double s = gait.step_smoothing_mm;
  return {Eigen::Vector3d(0, l / 2, 0), Eigen::Vector3d(0, -l / 2, 0),
          Eigen::Vector3d(0, -l / 2, h / 1.5), Eigen::Vector3d(0, 0, h),
          Eigen::Vector3d(0, l / 2 + s, h / 4)};
}

std::vector<Eigen::Vector3d> variableComplexityControlPoints(const VariableComplexityGait& gait) {
  const double front_y = std::max(gait.ground_front_y_mm, gait.ground_back_y_mm);
  const double back_y = std::min(gait.ground_front_y_mm, gait.ground_back_y_mm);
  const double centre_y = 0.5 * (front_y + back_y);
  const double k = gait.spline_scaling;
  const auto scaled = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(k * p.x(), (p.y() - centre_y) * k + centre_y, p.z());
  };

  const Eigen::Vector3d front = scaled({0, front_y, 0});
  const Eigen::Vector3d back = scaled({0, back_y, 0});
  std::array<Eigen::Vector3d, 3> air = {scaled(gait.air1_mm), scaled(gait.air2_mm),
                                        scaled(gait.air3_mm)};

  // All six orders of the air points, lexicographic from the identity; strictly shorter wins.
  std::array<int, 3> order = {0, 1, 2};
  std::vector<Eigen::Vector3d> best;
  double best_length = std::numeric_limits<double>::infinity();
  do {
    std::vector<Eigen::Vector3d> points = {front, back, air[order[0]], air[order[1]],
                                           air[order[2]]};
    const double length = LoopingSpline(points).totalLength();
    if (length < best_length) {
      best_length = length;
      best = std::move(points);
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

FootPath makeFootPath(const GaitParams& gait, std::optional<double> fixed_lift_duration) {
  const double lift = fixed_lift_duration.value_or(liftDuration(gait));
  if (const auto* high = std::get_if<HighLevelGait>(&gait)) {
    return FootPath(highLevelControlPoints(*high), high->step_length_mm, lift);
  }
  const auto& vc = std::get<VariableComplexityGait>(gait);
  return FootPath(variableComplexityControlPoints(vc), stepLengthMm(gait), lift);
}

}  // namespace dyret
