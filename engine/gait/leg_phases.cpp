#include "engine/gait/leg_phases.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dyret {

double legPhaseOffset(Leg leg, WalkDirection direction) {
  static constexpr std::array<double, 4> kForward = {0.00, 0.50, 0.75, 0.25};
  static constexpr std::array<double, 4> kReverse = {0.75, 0.25, 0.00, 0.50};
  return (direction == WalkDirection::kForward ? kForward : kReverse)[legIndex(leg)];
}

double legPhase(Leg leg, double gait_phase, WalkDirection direction) {
  const double phase = gait_phase + legPhaseOffset(leg, direction);
  const double fraction = phase - std::floor(phase);
  return fraction >= 1.0 ? 0.0 : fraction;
}

LiftOrder liftOrder(double lift_duration, WalkDirection direction) {
  // A leg lifts when its phase reaches the ground fraction g: at gait phase (g - offset) mod 1.
  const double ground_fraction = 1.0 - lift_duration;
  std::array<std::pair<double, Leg>, 4> lifts;
  for (Leg leg : kAllLegs) {
    double at = ground_fraction - legPhaseOffset(leg, direction);
    at -= std::floor(at);
    lifts[legIndex(leg)] = {at, leg};
  }
  std::sort(lifts.begin(), lifts.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  LiftOrder order{};
  for (int i = 0; i < 4; ++i) {
    order.legs[i] = lifts[i].second;
    order.lift_phase[i] = lifts[i].first;
  }
  return order;
}

}  // namespace dyret
