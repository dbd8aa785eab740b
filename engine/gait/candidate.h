#pragma once

#include "engine/gait/controller_rules.h"
#include "engine/gait/gait_params.h"
#include "engine/gait/ground_height.h"
#include "engine/model/morphology.h"

namespace dyret {

/// What is walked and evaluated: a gait on a body, with the controller's rules for its ground
/// height and its rear legs.
struct Candidate {
  GaitParams gait{HighLevelGait{}};
  Morphology morphology;
  GroundHeightRule ground;
  double rear_leg_offset_mm{0.0};               ///< see ControllerRules
  std::optional<double> fixed_lift_duration{};  ///< see ControllerRules

  ControllerRules rules() const {
    ControllerRules r{ground, rear_leg_offset_mm};
    r.fixed_lift_duration = fixed_lift_duration;
    return r;
  }
};

}  // namespace dyret
