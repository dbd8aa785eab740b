#include "engine/gait/stance_speed.h"

#include <algorithm>
#include <array>

namespace dyret {

double stanceSpeedMPerMin(const GaitPlanner& planner, int samples) {
  const int n = std::max(samples, 8);
  const double forward = planner.direction() == WalkDirection::kForward ? 1.0 : -1.0;
  // A foot on the ground is clamped to the ground height by the planner.
  const auto onGround = [&planner](Leg leg, const Eigen::Vector3d& target) {
    return target.z() <= planner.groundHeightMm(leg) + 1e-9;
  };
  double body_travel_mm = 0.0;  // over one period
  std::array<Eigen::Vector3d, 4> before = planner.footTargets(0.0);
  for (int i = 1; i <= n; ++i) {
    const std::array<Eigen::Vector3d, 4> after = planner.footTargets(double(i) / n);
    double backwards_mm = 0.0;
    int stance_legs = 0;
    for (Leg leg : kAllLegs) {
      const Eigen::Vector3d& a = before[std::size_t(legIndex(leg))];
      const Eigen::Vector3d& b = after[std::size_t(legIndex(leg))];
      if (onGround(leg, a) && onGround(leg, b)) {
        backwards_mm -= forward * (b.y() - a.y());
        ++stance_legs;
      }
    }
    if (stance_legs > 0) {
      body_travel_mm += backwards_mm / stance_legs;
    }
    before = after;
  }
  const double mm_per_s = body_travel_mm * planner.frequencyHz();
  return std::max(0.0, mm_per_s * 60.0 / 1000.0);
}

}  // namespace dyret
