#pragma once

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
  bool operator==(const ControllerRules&) const = default;
};

}  // namespace dyret
