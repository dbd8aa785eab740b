#pragma once

#include <optional>

#include "engine/gait/ground_height.h"

namespace dyret {

/// The gait controller's rules that differ between robot revisions (a revision file names them).
struct ControllerRules {
  // Not explicit: a ground rule alone is the rules of a controller with no rear-leg offset.
  ControllerRules(const GroundHeightRule& ground_rule = {}, double rear_offset_mm = 0.0)
      : ground(ground_rule), rear_leg_offset_mm(rear_offset_mm) {}

  GroundHeightRule ground;
  /// Added to the y of the two trailing legs' targets (mm) before a reverse walk mirrors them:
  /// the robot's controller used -30 (the rear feet further back) until 2019-09-09, 0 since.
  double rear_leg_offset_mm{0.0};
  /// The share of a period each foot is lifted, whatever the gait says: the controller of
  /// 2017-12-29 to 2018-10-02 took a lift duration but timed the spline with a fixed 90 % on the
  /// ground (BSplineGait's groundPercentGoal), so it lifted for 0.1. Unset: the gait's own.
  std::optional<double> fixed_lift_duration;
  bool operator==(const ControllerRules&) const = default;
};

}  // namespace dyret
