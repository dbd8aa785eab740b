#include "engine/gait/stance_speed.h"

#include <algorithm>
#include <cmath>

namespace dyret {

namespace {

/// On the ground at this phase: the planner clamps a foot on the ground to the ground height.
bool onGround(const GaitPlanner& planner, Leg leg, double phase) {
  return planner.footTarget(leg, phase).z() <= planner.groundHeightMm(leg) + 1e-9;
}

}  // namespace

double stanceSpeedMPerMin(const GaitPlanner& planner, int samples) {
  const int n = std::max(samples, 8);
  const double forward = planner.direction() == WalkDirection::kForward ? 1.0 : -1.0;
  double body_travel_mm = 0.0;  // over one period
  for (int i = 0; i < n; ++i) {
    const double a = double(i) / n;
    const double b = double(i + 1) / n;
    double backwards_mm = 0.0;
    int stance_legs = 0;
    for (Leg leg : kAllLegs) {
      if (!onGround(planner, leg, a) || !onGround(planner, leg, b)) {
        continue;
      }
      backwards_mm -= forward * (planner.footTarget(leg, b).y() - planner.footTarget(leg, a).y());
      ++stance_legs;
    }
    if (stance_legs > 0) {
      body_travel_mm += backwards_mm / stance_legs;
    }
  }
  const double mm_per_s = body_travel_mm * planner.frequencyHz();
  return std::max(0.0, mm_per_s * 60.0 / 1000.0);
}

}  // namespace dyret
