#pragma once

#include "engine/gait/gait_planner.h"

namespace dyret {

/// How fast the body would walk if no foot ever slipped: at each instant the feet on the ground
/// move backwards under the body at the same speed, and the body goes that speed forwards.
/// Averaged over one period (`samples` phases), wag included. It differs from the thesis'
/// theoretical speed (step length x frequency) by the share of the period a foot is on the
/// ground: a stroke walked in 90 % of the period carries the body 1/0.9 strokes a period. A
/// walk faster than this has feet that slide the body's way (or land early); a slower one, feet
/// that slip back or servos that lag. m/min, >= 0.
double stanceSpeedMPerMin(const GaitPlanner& planner, int samples = 5000);

}  // namespace dyret
